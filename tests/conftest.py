"""Test-wide settings: off-screen rendering (no display on CI machines) and one BLAS thread
per test process (``make test`` runs a worker per core; OpenBLAS's spinning threads on top slow
the step derivation's small eigenvalue problems a hundredfold). Both apply where numpy is not
imported yet, as under ``make test``, which also sets the BLAS variables itself."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")


_WARMED = False  # whether this worker has warmed the kernels (pytest_runtest_setup)


def _warp_group(item) -> bool:  # noqa: ANN001
    mark = item.get_closest_marker("xdist_group")
    return mark is not None and "warp" in (mark.args or (mark.kwargs.get("name"),))


def pytest_collection_modifyitems(config, items) -> None:  # noqa: ANN001
    """The Warp group first, then the tests marked ``compiles_kernels``, then the rest. Under
    ``make test`` (``--dist loadgroup``) one worker starts on the Warp group, the other on a
    marked test, which compiles the reference's kernels into the disk cache (60-80 s on a
    clean clone, under their lock); the first worker compiles the MuJoCo law path's meanwhile
    (:func:`pytest_runtest_setup`) and, with the Warp group, is busy about as long, so that
    neither waits for the other's compilation and each kernel compiles once."""

    def rank(item) -> int:  # noqa: ANN001
        if _warp_group(item):
            return 0
        return 1 if item.get_closest_marker("compiles_kernels") else 2

    items.sort(key=rank)  # stable: the file order within each rank


def pytest_runtest_setup(item) -> None:  # noqa: ANN001
    """Before the first test of the xdist worker that starts on the Warp group: the MuJoCo law
    path's kernels, a 0.05 s swim (~17 s to compile, loaded from the disk cache in ~1 s once
    cached); nothing in a run without workers."""
    global _WARMED
    if _WARMED:
        return
    _WARMED = True
    if os.environ.get("PYTEST_XDIST_WORKER") and _warp_group(item):
        import softsnake_mj
        from custom_model import scenarios

        softsnake_mj.simulate(scenarios.gait1(duration=0.05))
