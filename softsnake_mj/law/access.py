"""Raw access for the law's kernels: MuJoCo's structs read as words, and the law's tables.

MuJoCo hands its passive callback the ``mjModel`` and ``mjData`` structs as bare pointers; the
kernels read them as int64 words at the offsets of :mod:`.layout`, and the arrays they point to
through the intrinsics here. The tables (:mod:`.tables`) hold their arrays at offsets recorded
in their header: :func:`_at` and :func:`_id` read entry j of one.
"""

from __future__ import annotations

import numpy as np
from numba import njit, types
from numba.core.extending import intrinsic

from .layout import offsets

_OFF = offsets()
M_NQ, M_NV, M_NBODY, M_NJNT = _OFF["m_nq"], _OFF["m_nv"], _OFF["m_nbody"], _OFF["m_njnt"]
M_NNUM, M_NNUMDATA = _OFF["m_nnumeric"], _OFF["m_nnumericdata"]
M_NUSER, M_PARENT, M_DOFBODY = _OFF["m_nuserdata"], _OFF["m_body_parentid"], _OFF["m_dof_bodyid"]
M_NUMADR, M_NUMSIZE = _OFF["m_numeric_adr"], _OFF["m_numeric_size"]
M_NUMDATA, M_STEP = _OFF["m_numeric_data"], _OFF["m_timestep"]
D_QPOS, D_QVEL, D_XPOS, D_XMAT = _OFF["d_qpos"], _OFF["d_qvel"], _OFF["d_xpos"], _OFF["d_xmat"]
D_ANCHOR, D_CVEL = _OFF["d_xanchor"], _OFF["d_cvel"]
D_CDOF, D_COM = _OFF["d_cdof"], _OFF["d_subtree_com"]
D_QFRC, D_USER = _OFF["d_qfrc_passive"], _OFF["d_userdata"]
M_WORDS = max(v for k, v in _OFF.items() if k.startswith("m_")) + 1  # the words read, at most
D_WORDS = max(v for k, v in _OFF.items() if k.startswith("d_")) + 1


# -- pointers ------------------------------------------------------------------------------------
@intrinsic
def f64(typingctx, address):  # noqa: ANN001, ANN202 (numba intrinsic)
    """The int64 address as a float64 pointer."""
    sig = types.CPointer(types.float64)(types.int64)

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


@intrinsic
def i32(typingctx, address):  # noqa: ANN001, ANN202 (numba intrinsic)
    """The int64 address as an int32 pointer (MuJoCo's int arrays)."""
    sig = types.CPointer(types.int32)(types.int64)

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


@intrinsic
def i64(typingctx, address):  # noqa: ANN001, ANN202 (numba intrinsic)
    """A raw pointer as an int64 pointer (the structs read as words)."""
    sig = types.CPointer(types.int64)(types.voidptr)

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.bitcast(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


# -- table access ---------------------------------------------------------------------------------
@njit(cache=True, inline="always", error_model="numpy")
def at(tab: np.ndarray, slot: int, j: int) -> float:
    """Entry j of the array whose offset is in header slot ``slot``."""
    return tab[int(tab[slot]) + j]


@njit(cache=True, inline="always", error_model="numpy")
def ident(tab: np.ndarray, slot: int, j: int) -> int:
    return int(tab[int(tab[slot]) + j])
