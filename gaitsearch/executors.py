"""Where the gaits of a sweep run (``EXECUTORS``): generators of rows as the gaits finish.

"local": batched ``mujoco.rollout`` calls on MuJoCo (one thread per worker, no Python in the
step loop, every water), worker processes for the reference. "dask": one task per gait on a
Dask distributed cluster (a ``LocalCluster`` of worker processes when no scheduler address is
given). "warp": batches of worlds on MuJoCo Warp (the native water; the ``warp`` extra).
Every executor gives the same rows (warp: float32, within the error stated in docs/warp.md).
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from multiprocessing import get_context

from .config import SweepConfig
from .evaluate import evaluate, evaluate_batch
from .grid import GaitPoint
from .rows import SweepRow

EXECUTORS = ("local", "dask", "warp")
WARP_BATCH = 4096  # worlds per MuJoCo Warp batch (a GPU runs thousands at once)
CONNECT_TIMEOUT_S = 5.0  # how long to wait for a Dask scheduler before giving up [s]
# One BLAS thread per worker process: a worker per core, each with OpenBLAS's spinning threads,
# slows the reference's small linear algebra many times over (unless the caller chose).
BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


@contextmanager
def _one_blas_thread() -> Iterator[None]:
    """The BLAS thread counts of :data:`BLAS_THREADS` set to 1 where unset, for processes
    spawned inside (they read them at start), restored after."""
    unset = [name for name in BLAS_THREADS if name not in os.environ]
    os.environ.update(dict.fromkeys(unset, "1"))
    try:
        yield
    finally:
        for name in unset:
            os.environ.pop(name, None)


def run_local(points: list[GaitPoint], config: SweepConfig, workers: int) -> Iterator[SweepRow]:
    """Rows of ``points`` on this machine, ``workers`` rollout threads or processes."""
    if not points:
        return
    if config.batched:
        by_duration: dict[float, list[GaitPoint]] = {}
        for p in points:
            by_duration.setdefault(config.duration_for(p), []).append(p)
        for group in by_duration.values():
            for i in range(0, len(group), workers):
                yield from evaluate_batch(group[i : i + workers], config, threads=workers)
        return
    if workers == 1 or len(points) == 1:
        for p in points:
            yield evaluate(p, config)
        return
    if config.backend == "reference":
        # Compile (or load) the reference's kernels once here, so the spawned workers load the
        # on-disk cache instead of each compiling the same code at once.
        from custom_model.compiled import warm_up

        warm_up()
    # spawn: fresh interpreters, no forked copies of MuJoCo's or tqdm's threads
    pool_of = ProcessPoolExecutor(min(workers, len(points)), mp_context=get_context("spawn"))
    with _one_blas_thread(), pool_of as pool:
        futures = [pool.submit(evaluate, p, config) for p in points]
        try:
            for fut in as_completed(futures):
                yield fut.result()
        finally:
            for fut in futures:
                fut.cancel()


def run_warp(points: list[GaitPoint], config: SweepConfig) -> Iterator[SweepRow]:
    """Rows of ``points`` in MuJoCo Warp batches of up to WARP_BATCH worlds (any durations)."""
    if not points:
        return
    if config.mj_options is None or config.mj_options.water != "native":
        raise ValueError(
            "--executor warp runs MuJoCo's built-in water only: use --backend mujoco --water native"
        )
    from softsnake_mj.warp import available

    if not available():
        raise RuntimeError("--executor warp needs MuJoCo Warp: pip install 'softsnake[warp]'")
    for i in range(0, len(points), WARP_BATCH):
        yield from evaluate_batch(points[i : i + WARP_BATCH], config, engine="warp")


def connect(scheduler: str, timeout: float | None = None):
    """A Dask ``Client`` of the scheduler at ``scheduler``; a RuntimeError with one line naming
    the address when it cannot be reached within ``timeout`` [s] (default CONNECT_TIMEOUT_S)."""
    from distributed import Client

    timeout = CONNECT_TIMEOUT_S if timeout is None else timeout
    try:
        return Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise RuntimeError(
            f"cannot reach the Dask scheduler at {scheduler!r} within {timeout:g} s ({reason})"
        ) from None


def run_dask(
    points: list[GaitPoint], config: SweepConfig, workers: int, scheduler: str | None
) -> Iterator[SweepRow]:
    """Rows of ``points`` as Dask tasks (a LocalCluster of ``workers`` processes if no
    ``scheduler`` address is given)."""
    try:
        from distributed import Client, LocalCluster
        from distributed import as_completed as dask_completed
    except ImportError as exc:
        raise RuntimeError(
            "--executor dask needs Dask distributed: pip install 'softsnake[cluster]'"
        ) from exc
    if not points:
        return
    cluster = None
    if scheduler:
        client = connect(scheduler)
    else:
        cluster = LocalCluster(
            n_workers=workers, processes=True, threads_per_worker=1, dashboard_address=None
        )
        client = Client(cluster)
    try:
        futures = client.map(evaluate, points, config=config, pure=False)
        try:
            for fut in dask_completed(futures):
                yield fut.result()
        finally:
            client.cancel(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
