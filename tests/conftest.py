"""Test-wide settings: off-screen rendering (no display on CI machines) and one BLAS thread
per test process (``make test`` runs a worker per core; OpenBLAS's spinning threads on top slow
the step derivation's small eigenvalue problems a hundredfold). Both apply where numpy is not
imported yet, as under ``make test``, which also sets the BLAS variables itself."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")
