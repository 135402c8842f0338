"""The compiled path of the reference model: numba kernels and a compiled BDF.

Which is which: the numpy modules of ``custom_model`` (``kinematics``, ``dynamics``, ``water``,
``simulate.ReferenceModel``) are the readable specification of the equations and the oracle of
``tests/custom_model/test_compiled.py``; the kernels here compute the same equations in loops
(kinematics.py, dynamics.py, water.py, gaits.py, outputs.py) and integrate them with scipy's
BDF ported step for step (bdf.py), so a run pays Python only at its start and end. The water
laws' formulas are written once, compiled, in ``points_law.py`` and ``volume_law.py``: the
reference's kernels here and MuJoCo's step (``softsnake_mj.law``) call the same functions.

``custom_model.simulate`` chooses the path with ``SolverOptions.path``; scenarios the kernels
cannot run (a ``Gait.from_function`` callable, scipy's other methods, a pressure lag) run on the
numpy path (:func:`supported` says why). Compiled code is cached on disk (numba ``cache=True``,
stamped by :mod:`.cache`): the first run on a machine compiles for ~55-60 s, later processes
load it in ~0.5 s (:func:`warm_up` does either up front). Design and measured speed:
docs/reference-speed.md.
"""

from . import cache

cache.install()  # before any kernel module is imported and numba reads its cache

from .model import CompiledModel, integrate_compiled, supported, warm_up  # noqa: E402

__all__ = ["CompiledModel", "integrate_compiled", "supported", "warm_up"]
