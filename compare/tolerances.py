"""Every tolerance of the cross-validation, in one place, each with the reason for its value.

A metric passes when ``lo <= value <= hi``. Lengths are normalised by the rest body length
L = n L0 (0.45 m), forces by the weight W = n m g (2.943 N). The values were fixed from the
physics of the approximation (a 5-link-per-module chain, the lumped native water), before
looking at which scenarios pass, and are never tuned to make a verdict come true.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Tolerance:
    """Allowed range [lo, hi] of a metric's value and why that range."""

    lo: float
    hi: float
    why: str

    def passes(self, value: float) -> bool:
        return bool(self.lo <= value <= self.hi)

    def describe(self) -> str:
        if self.lo == float("-inf"):
            return f"<= {self.hi:g}"
        if self.hi == float("inf"):
            return f">= {self.lo:g}"
        return f"[{self.lo:g}, {self.hi:g}]"


INF = float("inf")

TOLERANCES: dict[str, Tolerance] = {
    # -- trajectories ----------------------------------------------------------------------------
    "head_rms": Tolerance(
        0.0,
        0.05,
        "RMS head distance / L. A gait swims ~0.15 L in three periods and turns ~20 deg; 5 % of "
        "L is a third of the distance swum: it separates a swim that agrees in direction and "
        "amount from one that does not. A drop is a 0.3 m fall: 5 % L is 7 % of it.",
    ),
    "head_max": Tolerance(
        0.0,
        0.15,
        "Maximum head distance / L: 15 % L = 68 mm allows a brief lag (a splash arriving one "
        "or two frames apart) but not a different end state.",
    ),
    "tail_rms": Tolerance(
        0.0, 0.05, "RMS tail distance / L (the base of module 1), for the reasons of head_rms."
    ),
    "tail_max": Tolerance(0.0, 0.15, "Maximum tail distance / L, for the reasons of head_max."),
    "com_rms": Tolerance(
        0.0,
        0.04,
        "RMS centre-of-mass distance / L: the CoM carries no bending oscillation, only the "
        "swim and the fall, so it is held tighter than the ends.",
    ),
    "com_max": Tolerance(
        0.0, 0.12, "Maximum CoM distance / L: a brief lag allowed, as head_max, held tighter."
    ),
    "bend_rms": Tolerance(
        0.0,
        0.15,
        "RMS difference of the module bend angles phi_j [rad]: the gaits bend +-2.6 rad; 0.15 "
        "rad (< 6 % of that) leaves room for the chain's split of the bend into steps, not for "
        "a different stiffness (1.5 K changes phi by ~30 %).",
    ),
    "extension_rms": Tolerance(
        0.0,
        0.003,
        "RMS difference of the mean module extensions [m]: they swing 0..65 mm; 3 mm is ~5 % "
        "of the swing, above the chain's chord error (~2 mm at phi/N = 0.5 rad).",
    ),
    "heading_rms": Tolerance(
        0.0,
        10.0,
        "RMS difference of the body heading (tail to head) [deg]: the gaits swing it by tens "
        "of degrees; 10 deg is a clear, visible disagreement.",
    ),
    # -- water forces ----------------------------------------------------------------------------
    "water_fz_rms": Tolerance(
        0.0,
        0.10,
        "RMS difference of the total vertical water force / W over time: 10 % of the weight "
        "allows the splash at a drop's impact to be resolved by different steps (the force "
        "jumps to several W for ~0.1 s) while the floating balance must agree.",
    ),
    "water_fxy_rms": Tolerance(
        0.0,
        0.02,
        "RMS difference of the horizontal water force / W: the propulsive drag is ~1e-3 W while "
        "swimming; 2 % W catches any drag law off by a factor, not the sampling of a splash.",
    ),
    "equilibrium_force": Tolerance(
        0.0,
        0.005,
        "Largest |mean vertical water force / W - 1| of the two backends once floating (last "
        "second of a drop, last period of a gait): static balance demands 0; 0.5 % is the MuJoCo "
        "acceptance bound (SPEC asks 0.1 % of the reference).",
    ),
    "submerged_mean_diff": Tolerance(
        0.0,
        10.0,
        "Mean |difference| of the submerged point counts over time [points]: floating flat, "
        "62 points are wet (two rows of 31); 10 is a third of a row, what a slight roll moves.",
    ),
    "equilibrium_depth": Tolerance(
        0.0,
        0.5e-3,
        "|difference| of the floating base height [m] (drop): both backends balance the same 62 "
        "springs k_w on the same ring geometry, so the depths must agree; 0.5 mm is 4 % of the "
        "11.4 mm draft.",
    ),
    # -- water forces under the "volume" law (SPEC 4b; slices instead of skin points) ----------
    "displaced_volume_rms": Tolerance(
        0.0,
        0.10,
        "RMS difference of the displaced hull volume sum A ds, times rho g / W, over time (the "
        "volume law's counterpart of the submerged point count): rho g V is the buoyancy, so "
        "this is water_fz_rms for the buoyancy alone, with its 10 % W for a splash resolved by "
        "different steps.",
    ),
    "equilibrium_depth_volume": Tolerance(
        0.0,
        0.21e-3,
        "|difference| of the floating base height [m] (drop, volume law): MuJoCo floats at the "
        "law's depth within 1 % of the draft R + d = 20.96 mm.",
    ),
    # -- swimming --------------------------------------------------------------------------------
    "speed_ratio": Tolerance(
        0.75,
        1.33,
        "MuJoCo speed / reference speed over the last two periods: within 25 % either way. "
        "Speed is a small difference of large drag forces, so it is the most sensitive output; "
        "a factor 1.5 in drag or stiffness moves it beyond this range.",
    ),
    "speed_ratio_volume": Tolerance(
        0.9,
        1.1,
        "MuJoCo speed / reference speed under the volume law: 10 %. Tighter "
        "than speed_ratio because the volume law's anisotropic drag pushes the body 4 to 7 "
        "times harder than the points law's isotropic drag, so speed is less of a small "
        "difference of large forces.",
    ),
    "swimming_heading": Tolerance(
        0.0,
        15.0,
        "|difference| of the swimming direction [deg] over the last two periods: the snake turns "
        "while it swims; 15 deg tells a drift from a different swim.",
    ),
    "ranking": Tolerance(
        1.0,
        1.0,
        "1 when both backends rank gait 1 against gait 2 the same way (the paper's claim is "
        "that gait 1 is faster; what matters here is that the backends agree).",
    ),
}


# -- the validation envelope (``compare.envelope``) ----------------------------------------------
# Per MuJoCo water, the targets every envelope case must meet, fixed before the envelope was
# run: the default path ("law": the law itself at
# every step) differs from the reference only by discretisation (chain, step), so it is held to
# what the paper's gaits need to be told apart; "native" (MuJoCo's built-ins, lumped per link, no
# free surface) is a model approximation and gets twice the path room.
ENVELOPE_TARGETS: dict[str, dict[str, Tolerance]] = {
    "law": {
        "speed_error": Tolerance(
            0.0,
            0.05,
            "|v_mujoco - v_reference| / max(v_reference, floor) over the last two periods: 5 %. "
            "Speed is a small difference of large drag forces; 5 % keeps the ranking "
            "of gaits whose speeds differ by 10 % and more, what a gait search on MuJoCo needs.",
        ),
        "head_rms": Tolerance(
            0.0,
            0.03,
            "RMS head distance / L: 0.03 L = 13.5 mm, a fifth of what a wave gait swims in "
            "three periods (~0.15 L): a swim that agrees in direction and amount.",
        ),
        "com_rms": Tolerance(
            0.0,
            0.03,
            "RMS centre-of-mass distance / L: 0.03 L, as head_rms; the CoM carries no "
            "bending oscillation, so it is the cleaner measure of swim and fall.",
        ),
    },
    "native": {
        "speed_error": Tolerance(
            0.0,
            0.10,
            "Speed error as for the points path, 10 %: native lumps the law (one drag needle "
            "per link, two support actuators per two links) and has no free surface.",
        ),
        "head_rms": Tolerance(
            0.0, 0.05, "RMS head distance / L: 0.05 L, the paper job's head_rms."
        ),
        "com_rms": Tolerance(
            0.0,
            0.05,
            "RMS CoM distance / L: 0.05 L, the lumped water's room, as head_rms.",
        ),
    },
}

# The speed error's normaliser for gaits that barely swim: delta = 0 and delta = pi are standing
# waves (the reference swims < 0.01 mm/s), where a ratio of speeds is 0/0. The error is taken
# relative to max(v_reference, floor), floor = ENVELOPE_SPEED_FLOOR body lengths per gait period
# (0.01 L / period = 0.72 mm/s at omega 1): a fifth of what the paper's gait 1 swims (0.051 L per
# period); below it, MuJoCo must not swim more than 5 % (10 %) of the floor either.
ENVELOPE_SPEED_FLOOR = 0.01


# -- the crawling studies (``compare.crawl``, SPEC 4d) -------------------------------------------
# The ground's forces, on both MuJoCo paths (``MjcfOptions.ground``): the normal force carries the
# weight on both by construction, so these hold both to the law.
GROUND_TOLERANCES: dict[str, Tolerance] = {
    "ground_fz_rms": Tolerance(
        0.0,
        0.10,
        "RMS difference of the total normal ground force / W over time: 10 % of the weight, "
        "water_fz_rms's room for an impact resolved by different steps (a 3 cm drop lands at "
        "0.77 m/s on k_g = 2e4 N/m per metre: the force peaks near 13 W for ~20 ms, one or two "
        "30 Hz samples), while the support of a body at rest or crawling (the weight plus its "
        "vertical accelerations, a few per cent of g) must agree.",
    ),
    "ground_fxy_rms": Tolerance(
        0.0,
        0.02,
        "RMS difference of the total friction force / W: the friction on the whole body is its "
        "mass times the CoM's horizontal acceleration, ~1e-3 W for crawls of mm/s swinging at "
        "0.5-2 rad/s; 2 % W, water_fxy_rms's bound, catches friction that one backend applies "
        "unbalanced (a lunge, a slip), not the sampling of the start.",
    ),
    "ground_support": Tolerance(
        0.0,
        0.005,
        "Largest |mean normal ground force / W - 1| of the two backends at rest (the drop's "
        "last second) or over the last gait period (a periodic vertical motion has no mean "
        "acceleration): static balance demands 0; 0.5 %, equilibrium_force's bound.",
    ),
}

# Per MuJoCo ground path, the verdict's targets on the crawls' speed and paths: the values of
# ENVELOPE_TARGETS, never tuned to the crawls. "law" (the ground law at every step) differs from the
# reference only by discretisation (the chain's contact lines, the step); "native" (MuJoCo's soft
# contacts of spheres on the tubes) lumps the contact on four points per link and has one
# isotropic friction coefficient, so it is judged only where the law's friction is isotropic
# (``compare.deviations``: the anisotropic crawls are its documented deviation).
CRAWL_TARGETS: dict[str, dict[str, Tolerance]] = {
    "law": {
        "speed_error": Tolerance(
            0.0,
            0.05,
            "|v_mujoco - v_reference| / max(v_reference, floor) over the last two periods: 5 %, "
            "the envelope's. The paper's gaits crawl at speeds a factor 8 apart (gait 1 ~0.44, "
            "gait 2 ~3.6 mm/s) and the extension wave between them (~1.3 mm/s): 5 % keeps every "
            "ranking of the studies and tells a friction off by 10 % (the crawl's thrust is a "
            "difference of friction forces: it moves the speed by more).",
        ),
        "head_rms": Tolerance(
            0.0,
            0.03,
            "RMS head distance / L: 0.03 L = 13.5 mm, the envelope's, an eighth of what gait 2 "
            "crawls in three periods (~0.3 L): a crawl that agrees in direction and amount. "
            "Gait 1 crawls only ~0.04 L; its amount is judged by speed_error.",
        ),
        "com_rms": Tolerance(
            0.0,
            0.03,
            "RMS centre-of-mass distance / L: 0.03 L, as head_rms; the CoM carries no bending "
            "swing, so it is the cleaner measure of the crawl and the fall.",
        ),
    },
    "native": {
        "speed_error": Tolerance(
            0.0,
            0.10,
            "Speed error as for the law path, 10 %: native lumps the tube contact on four "
            "spheres per link, each a soft contact of MuJoCo's (its friction cone solved, not "
            "regularised at the slip speed).",
        ),
        "head_rms": Tolerance(
            0.0, 0.05, "RMS head distance / L: 0.05 L, the envelope's native room."
        ),
        "com_rms": Tolerance(0.0, 0.05, "RMS CoM distance / L: 0.05 L, as head_rms."),
    },
}

# The crawl speed error's normaliser for crawls that barely move: a ratio of speeds is
# ill-conditioned where the thrust is a small residual of friction forces that nearly cancel
# over a period (a serpentine wave on isotropic friction). The error is taken relative to
# max(v_reference, floor), floor = CRAWL_SPEED_FLOOR body lengths per gait period (0.005 L per
# period = 2.25 mm per period, 0.18 mm/s at omega 0.5): half of what the slowest of the paper's
# gaits crawls on the law's friction (gait 1, ~0.012 L per period), so every anisotropic paper
# crawl is judged against its own speed; below it, MuJoCo may differ by 5 % (10 %) of the floor,
# 0.11 mm (0.22 mm) of CoM travel per period.
CRAWL_SPEED_FLOOR = 0.005
