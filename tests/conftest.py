"""Test-wide settings: off-screen rendering (no display on CI machines) and one BLAS thread
per test process (``make test`` runs a worker per core; OpenBLAS's spinning threads on top slow
the step derivation's small eigenvalue problems a hundredfold). Both apply where numpy is not
imported yet, as under ``make test``, which also sets the BLAS variables itself."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")


def pytest_collection_modifyitems(config, items) -> None:  # noqa: ANN001
    """The Warp group first. Under ``make test`` (``--dist loadgroup``) one worker then starts
    on it, which needs none of the reference's numba kernels, while the other compiles them
    into the disk cache; the first worker loads them from there afterwards, so a clean clone
    compiles the reference once instead of once per worker."""

    def grouped(item) -> bool:  # noqa: ANN001
        mark = item.get_closest_marker("xdist_group")
        return mark is not None and "warp" in (mark.args or (mark.kwargs.get("name"),))

    items[:] = [i for i in items if grouped(i)] + [i for i in items if not grouped(i)]
