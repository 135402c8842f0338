"""The job's second process: what ``softsnake paper`` runs beside its studies on a second core
(the kernels' warm-up, the MuJoCo runs that need no reference, the videos)."""

from __future__ import annotations

import functools
import multiprocessing
import os
from collections.abc import Callable
from typing import TypeVar

from custom_model import scenarios

T = TypeVar("T")


def usable_cores() -> int:
    """The cores this process may run on (its CPU affinity, else the machine's count)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


class Background:
    """The job's second process (``spawn``: a fresh interpreter and off-screen GL context),
    running submitted calls one after another in submission order; or, where ``enabled`` is
    False, none: each call then runs in the caller when its result is asked for.

    A failure in the child is raised where its result is asked for.
    """

    def __init__(self, enabled: bool) -> None:
        self._pool = multiprocessing.get_context("spawn").Pool(1) if enabled else None
        self._warm: Callable[[], object] | None = None

    @property
    def active(self) -> bool:
        """Whether a second process runs the calls."""
        return self._pool is not None

    def submit(self, fn: Callable[..., T], *args: object, **kwargs: object) -> Callable[[], T]:
        """Queue ``fn(*args, **kwargs)``; returns the function that waits for its result."""
        if self._pool is None:
            return functools.partial(fn, *args, **kwargs)
        return self._pool.apply_async(fn, args, kwargs).get

    def warm(self) -> None:
        """Queue :func:`warm_kernels` (in a second process only: alone, the first runs
        compile what they need)."""
        if self._pool is not None:
            self._warm = self.submit(warm_kernels)

    def wait_warm(self) -> None:
        """Wait for the child's kernels (:meth:`warm`, when queued): on a machine's first
        run, waiting for a compilation in progress costs less than compiling it again here."""
        if self._warm is not None:
            self._warm()
            self._warm = None

    def join(self) -> None:
        """Wait for the child to finish what was submitted and stop it."""
        if self._pool is not None:
            self._pool.close()
            self._pool.join()
            self._pool = None

    def close(self) -> None:
        """Stop the child, also in the middle of a call (after an error or an interrupt);
        nothing once :meth:`join` has run."""
        if self._pool is not None:
            self._pool.terminate()
            self._pool = None


def warm_kernels() -> None:
    """Load the numba kernels a first run compiles, from the disk cache, or compile them into
    it: the reference's Jacobian and output kernels (``warm_up(solver=False)``: the main
    job's first reference run compiles its solver meanwhile and then finds these cached) and
    MuJoCo's law path (a 0.05 s run of gait 1, ~15 s to compile). Run first in the job's
    second process (:class:`Background`), so that on a machine's first run the compilations
    share the two cores."""
    import softsnake_mj
    from custom_model.compiled import warm_up

    warm_up(solver=False)
    softsnake_mj.simulate(scenarios.gait1(duration=0.05))
