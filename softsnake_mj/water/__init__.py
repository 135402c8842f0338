"""Water on the MuJoCo chain: which water acts, and MuJoCo's native approximation of the laws.

    mode           acting_water: which water acts (the one decision)
    coefficients   the native points water's MuJoCo coefficients, derived from the law
    volume_native  the native volume water's coefficients and groups
    readout        NativeReadout: what the native points water applied, per skin point
    volume_readout HullNativeReadout: the same for the native volume water

The law itself, inside every MuJoCo step, is :mod:`softsnake_mj.law`. Only the light modules
are imported here; the readouts need the compiled model's layout (``softsnake_mj.model``) and
are imported from their modules.
"""

from .coefficients import NativeCoefficients, native_coefficients, water_coefficients
from .mode import SUPPORTED_LAWS, acting_water

__all__ = [
    "SUPPORTED_LAWS",
    "NativeCoefficients",
    "acting_water",
    "native_coefficients",
    "water_coefficients",
]
