"""Options of the MuJoCo approximation of the snake (what the MJCF generator may vary).

Vocabulary, the same in ``MjcfOptions``, ``softsnake_mj.suite.load``, the Gymnasium ids and the
command line: the **law** is ``WaterParams.model`` ("points", "volume", "none"); the **water** is
how MuJoCo executes it, ``MjcfOptions.water``: "law" (the law itself inside every physics step)
or "native" (MuJoCo's own actuators and fluid model approximating it). A combination that would
be ignored or contradict raises a ValueError naming both fields, here or, where it involves the
``WaterParams``, where the model is built (:func:`softsnake_mj.water.acting_water`).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

from .water.coefficients import NativeCoefficients

COUPLINGS = ("equality", "free")
WATERS = ("law", "native")
GROUNDS = ("law", "native")  # MjcfOptions.ground: the ground law in every step, or MuJoCo's
WATER_ALIASES = {"points": "law"}  # the name the law water had, still accepted (a warning)
INTEGRATORS = ("implicitfast", "implicit", "discrete", "Euler", "RK4")
SPLITTABLE_INTEGRATORS = ("implicitfast", "implicit", "discrete", "Euler")  # mj_step1 / mj_step2
IMPLICIT_TENDON_DAMPING = ("implicitfast", "implicit", "discrete")
EXPLICIT_TENDON_DAMPING = ("Euler", "RK4")
ACTUATIONS = ("spatial", "fixed")
ROOTS = ("tail", "middle")
LINKS_RANGE = (2, 32)
DEFAULT_LINKS = 10
DEFAULT_TRANSIENT_TIME = 0.25  # s, how long the start is refined when it is
DEFAULT_COUPLING_STIFFNESS = 1.0
# The defaults of the fields the coordinate maps need too (softsnake_mj.model.coordinates):
# one place, so a model built with MjcfOptions() and a pose mapped without options agree.
DEFAULT_ACTUATION = "fixed"
DEFAULT_ROOT = "middle"


@dataclass(frozen=True)
class MjcfOptions:
    """How the continuum snake is discretised for MuJoCo.

    Attributes:
        links_per_module: rigid links (joint pairs) per soft module, in [2, 32]. The default 10
            puts every skin ring on a link node or half-way between two (exact Bezier
            midpoints) and is the smallest count that meets the validation envelope's targets
            (fewer links swim measurably fast: ``docs/validation.md``, "Choosing the
            defaults").
        coupling: "equality" (the links of a module keep equal joint values: constant
            curvature as the reference; under "fixed" actuation by the modal coupling, every
            uneven mode of a module equally stiff, under "spatial" by stiff neighbour
            tendons; see :func:`softsnake_mj.model.coupling_gains`, also for why not MuJoCo
            equality constraints) or "free" (the actuator tendons only).
        water: how MuJoCo executes ``WaterParams.model``'s law: "law" (default: the law
            itself inside every physics step, on the skin points for "points", on the hull
            slices for "volume", as MuJoCo's compiled passive callback,
            :mod:`softsnake_mj.law`) or "native" (MuJoCo's own actuators and fluid model
            approximating the law, see ``docs/mujoco.md``). No water is
            ``WaterParams(model="none")``; "points", the name "law" had, is accepted with a
            DeprecationWarning.
        timestep: physics step [s]; None derives it from the stiffest mode and, for the
            skin law, the explicit support damping (:func:`softsnake_mj.model.derive_timestep`).
        integrator: MuJoCo integrator (default "Euler": with fixed actuators the stiff
            actuator damping is joint damping, which Euler treats implicitly, and the water's
            drag stays explicit and cheap). "implicitfast" treats tendon damping implicitly
            too (needed with spatial actuators: explicit, they diverge within milliseconds
            at eta = 90 N s/m, so "spatial" with "Euler" or "RK4" is an error). "RK4"
            treats every damping explicitly (its derived step is small) and takes whole
            steps only: a law step is not split there (the law's kernel scales its
            explicit damping instead, as in a batch; ``softsnake_mj.stepper``).
        ground: how MuJoCo executes the ground law of a scenario with a ground (SPEC 4d):
            None or "law" (the law itself inside every physics step, on the modules' arcs, as
            the water's) or "native" (MuJoCo's own soft contacts of the tubes with a plane;
            its friction is symmetric, ``docs/ground.md``). Set only with a ground.
        native: the "native" water's MuJoCo coefficients of the points law; None derives
            them from ``WaterParams`` (:func:`softsnake_mj.water.native_coefficients`),
            otherwise these values are used as given (the hook the cross-validation fits
            them through). Only with ``water="native"`` (and the points law).
        actuation: the actuators' kinematics: "fixed" (default; fixed tendons
            l = sum s_k + r sum theta_k, the
            reference's l = L + r phi exactly, with the actuator damping as joint damping
            on the coupled manifold, which every integrator treats implicitly;
            ``docs/mujoco.md``, "Fixed actuators") or "spatial" (tendons through a site on
            every node, 2 per module: a chord, not the arc, of a bent module).
        transient_substeps: physics substeps per step during ``transient_time`` after the
            start (default 16; 1: none): the violent joint rates of a stepped-on gait are where
            the first-order step error builds up (``docs/mujoco.md``, "Momentum").
        transient_time: how long the start is refined [s] (None: 0.25 s); only with
            ``transient_substeps`` > 1.
        root: which link carries the free joint: "middle" (default: the middle node; the
            chain branches both ways, which cuts the step's momentum error,
            ``docs/mujoco.md``, "Momentum") or "tail" (link0, the reference's base). The
            reference coordinates are the same either way
            (:func:`softsnake_mj.model.qpos_from_reference`'s ``root``).
        coupling_stiffness: multiplier of the equal-joint coupling's stiffness
            (:func:`softsnake_mj.model.coupling_gains`), in (0, 100]. Stiffer holds the
            modules closer to the reference's constant curvature where a stepped-on start
            loads them unevenly, and lowers the explicit stability limit in proportion
            (the derived step follows; ``accurate()`` uses 4, ``docs/mujoco.md``,
            "Coupling"). None: 1; only with ``coupling="equality"``.

    Raises:
        ValueError: a field out of its range, or fields that contradict (both named).
    """

    links_per_module: int = DEFAULT_LINKS
    coupling: str = "equality"
    water: str = "law"
    timestep: float | None = None
    integrator: str = "Euler"
    native: NativeCoefficients | None = None
    ground: str | None = None
    actuation: str = DEFAULT_ACTUATION
    transient_substeps: int = 16
    transient_time: float | None = None
    root: str = DEFAULT_ROOT
    coupling_stiffness: float | None = None

    @classmethod
    def fast(cls, **overrides: object) -> MjcfOptions:
        """The fast end of the accuracy-speed table (``benchmarks/mujoco_tradeoff.py``,
        ``docs/validation.md``, "Accuracy against speed"): the default mechanism with 5
        links per module at 1/240 s (the start refined 16x). Every paper verdict passes; the
        5-link chain swims measurably fast on other waves. ``overrides`` replace single
        fields."""
        return cls(**{**dict(links_per_module=5, timestep=1 / 240), **overrides})

    @classmethod
    def accurate(cls, **overrides: object) -> MjcfOptions:
        """The accurate end: the default mechanism and 10 links with the coupling 4 times
        stiffer at the step derived for it (1/990 s) and the start refined 8x, at about half
        the defaults' speed: the coupling's give in a stepped-on start is what is left of
        the paths' error at the defaults (the table in ``docs/validation.md``, "Accuracy
        against speed"). ``overrides`` replace single fields."""
        return cls(
            **{
                **dict(links_per_module=10, coupling_stiffness=4.0, transient_substeps=8),
                **overrides,
            }
        )

    def __post_init__(self) -> None:
        lo, hi = LINKS_RANGE
        n = self.links_per_module
        if isinstance(n, bool) or not isinstance(n, int) or not lo <= n <= hi:
            raise ValueError(
                f"MjcfOptions.links_per_module must be an integer in [{lo}, {hi}], got {n!r}"
            )
        if self.coupling not in COUPLINGS:
            raise ValueError(
                f"MjcfOptions.coupling must be one of {COUPLINGS}, got {self.coupling!r}"
            )
        if self.water in WATER_ALIASES:
            warnings.warn(
                f"MjcfOptions(water={self.water!r}) is now water={WATER_ALIASES[self.water]!r} "
                "(the law itself comes from WaterParams.model)",
                DeprecationWarning,
                stacklevel=3,
            )
            object.__setattr__(self, "water", WATER_ALIASES[self.water])
        if self.water == "none":
            raise ValueError(
                "MjcfOptions.water='none' is gone: no water is WaterParams(model='none'); "
                f"MjcfOptions.water is one of {WATERS}"
            )
        if self.water not in WATERS:
            raise ValueError(f"MjcfOptions.water must be one of {WATERS}, got {self.water!r}")
        if self.ground is not None and self.ground not in GROUNDS:
            raise ValueError(
                f"MjcfOptions.ground must be None or one of {GROUNDS}, got {self.ground!r}"
            )
        if self.timestep is not None:
            dt = self.timestep
            ok = isinstance(dt, (int, float)) and not isinstance(dt, bool) and math.isfinite(dt)
            if not ok or not 1e-6 <= dt <= 0.05:
                raise ValueError(
                    f"MjcfOptions.timestep must be None or in [1e-06, 0.05] s, got {dt!r}"
                )
        if self.integrator not in INTEGRATORS:
            raise ValueError(
                f"MjcfOptions.integrator must be one of {INTEGRATORS}, got {self.integrator!r}"
            )
        if self.actuation not in ACTUATIONS:
            raise ValueError(
                f"MjcfOptions.actuation must be one of {ACTUATIONS}, got {self.actuation!r}"
            )
        if self.root not in ROOTS:
            raise ValueError(f"MjcfOptions.root must be one of {ROOTS}, got {self.root!r}")
        sub = self.transient_substeps
        if isinstance(sub, bool) or not isinstance(sub, int) or not 1 <= sub <= 64:
            raise ValueError(
                f"MjcfOptions.transient_substeps must be an integer in [1, 64], got {sub!r}"
            )
        tt = self.transient_time
        if tt is not None:
            if isinstance(tt, bool) or not isinstance(tt, (int, float)) or not 0.0 <= tt <= 10.0:
                raise ValueError(
                    f"MjcfOptions.transient_time must be None or in [0, 10] s, got {tt!r}"
                )
            if sub == 1:
                raise ValueError(
                    f"MjcfOptions.transient_time={tt!r} has no effect with "
                    "MjcfOptions.transient_substeps=1 (no refined start)"
                )
        cs = self.coupling_stiffness
        if cs is not None:
            ok = isinstance(cs, (int, float)) and not isinstance(cs, bool) and math.isfinite(cs)
            if not ok or not 0.0 < cs <= 100.0:
                raise ValueError(
                    f"MjcfOptions.coupling_stiffness must be None or in (0, 100], got {cs!r}"
                )
            if self.coupling != "equality":
                raise ValueError(
                    f"MjcfOptions.coupling_stiffness={cs!r} has no effect with "
                    f"MjcfOptions.coupling={self.coupling!r} (no coupling to stiffen)"
                )
        if self.native is not None:
            if not isinstance(self.native, NativeCoefficients):
                raise ValueError(
                    "MjcfOptions.native must be None or a NativeCoefficients, "
                    f"got {type(self.native).__name__}"
                )
            if self.water != "native":
                raise ValueError(
                    "MjcfOptions.native (coefficients) has no effect with "
                    f"MjcfOptions.water={self.water!r}; it sets the 'native' water's"
                )
        if self.actuation == "spatial" and self.integrator in EXPLICIT_TENDON_DAMPING:
            raise ValueError(
                f"MjcfOptions.actuation='spatial' puts the actuators' damping on tendons, "
                f"which MjcfOptions.integrator={self.integrator!r} treats explicitly (at "
                "eta = 90 N s/m the chain diverges within milliseconds); choose one of "
                f"{IMPLICIT_TENDON_DAMPING}, or actuation='fixed'"
            )

    @property
    def refine_time(self) -> float:
        """How long the start is refined [s] (``transient_time``, or its default)."""
        return DEFAULT_TRANSIENT_TIME if self.transient_time is None else self.transient_time

    @property
    def coupling_scale(self) -> float:
        """The coupling's stiffness multiplier (``coupling_stiffness``, or 1)."""
        cs = self.coupling_stiffness
        return DEFAULT_COUPLING_STIFFNESS if cs is None else float(cs)
