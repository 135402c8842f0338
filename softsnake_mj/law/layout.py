"""Where the fields MuJoCo's step hands the law sit in the ``mjModel`` and ``mjData`` structs.

The law runs inside ``mj_step`` as MuJoCo's passive-force callback (:mod:`.kernel`), which
receives the two structs as bare pointers. The offsets of the fields it reads are taken from the
installed MuJoCo's own description of its structs (``mujoco.introspect``, generated from the
headers of the same release) by mirroring them as ``ctypes`` structures, and checked against the
arrays the Python bindings expose (:func:`check`), so a MuJoCo whose layout differs fails loudly
at import instead of reading the wrong memory.

Every offset is in 8-byte words: the fields read are pointers, ``mjtSize`` counts and the
``mjtNum`` step, all 8-byte aligned.
"""

from __future__ import annotations

import ctypes
from functools import cache

import mujoco
from mujoco.introspect import ast_nodes, structs

_SCALARS = {
    "mjtNum": ctypes.c_double,
    "double": ctypes.c_double,
    "float": ctypes.c_float,
    "int": ctypes.c_int,
    "unsigned int": ctypes.c_uint,
    "mjtSize": ctypes.c_int64,
    "size_t": ctypes.c_size_t,
    "uintptr_t": ctypes.c_size_t,
    "uint64_t": ctypes.c_uint64,
    "mjtBool": ctypes.c_ubyte,
    "mjtByte": ctypes.c_ubyte,
    "unsigned char": ctypes.c_ubyte,
    "char": ctypes.c_char,
}
# The fields the kernel reads (struct, field): counts and arrays of mjModel, arrays of mjData.
MODEL_FIELDS = (
    "nq", "nv", "nbody", "njnt", "nnumeric", "nnumericdata", "nuserdata", "body_parentid",
    "dof_bodyid", "numeric_adr", "numeric_size", "numeric_data",
)  # fmt: skip
DATA_FIELDS = (
    "qpos", "qvel", "xpos", "xmat", "xanchor", "cvel", "cdof", "subtree_com", "qfrc_passive",
    "userdata",
)  # fmt: skip


def _ctype(t: object) -> type:
    if isinstance(t, ast_nodes.PointerType):
        return ctypes.c_void_p
    if isinstance(t, ast_nodes.ArrayType):
        count = 1
        for extent in t.extents:
            count *= extent
        return _ctype(t.inner_type) * count
    if isinstance(t, ast_nodes.AnonymousStructDecl):
        return type("anonymous", (ctypes.Structure,), {"_fields_": _fields(t.fields)})
    if isinstance(t, ast_nodes.ValueType):
        if t.name in _SCALARS:
            return _SCALARS[t.name]
        if t.name in structs.STRUCTS:
            return mirror(t.name)
        if t.name.startswith("mjt"):  # an enum
            return ctypes.c_int
    raise TypeError(f"no ctypes mirror for {t!r}")


def _fields(fields: tuple) -> list[tuple[str, type]]:
    return [(f.name, _ctype(f.type)) for f in fields]


@cache
def mirror(name: str) -> type:
    """A ``ctypes.Structure`` laid out as MuJoCo's struct ``name`` (``mujoco.introspect``)."""
    return type(name, (ctypes.Structure,), {"_fields_": _fields(structs.STRUCTS[name].fields)})


def _word(struct: type, field: str) -> int:
    offset = getattr(struct, field).offset
    if offset % 8:
        raise RuntimeError(f"{struct.__name__}.{field} is not 8-byte aligned (offset {offset})")
    return offset // 8


@cache
def offsets() -> dict[str, int]:
    """Word offsets of the fields the kernel reads: ``m_<field>`` in mjModel (``m_timestep``:
    ``opt.timestep``), ``d_<field>`` in mjData; checked once (:func:`check`)."""
    model, data, option = mirror("mjModel"), mirror("mjData"), mirror("mjOption")
    out = {f"m_{f}": _word(model, f) for f in MODEL_FIELDS}
    out |= {f"d_{f}": _word(data, f) for f in DATA_FIELDS}
    timestep = model.opt.offset + option.timestep.offset
    if timestep % 8:
        raise RuntimeError("mjOption.timestep is not 8-byte aligned")
    out["m_timestep"] = timestep // 8
    check(out)
    return out


def check(out: dict[str, int]) -> None:
    """Compare the offsets with a compiled model's and data's own arrays and counts.

    Raises:
        RuntimeError: a field is not where the mirror puts it (a MuJoCo whose struct layout
            ``mujoco.introspect`` does not describe).
    """
    m = mujoco.MjModel.from_xml_string(
        '<mujoco><size nuserdata="3"/><custom><numeric name="probe" data="1 2"/></custom>'
        '<worldbody><body><freejoint/><geom size=".1"/><body pos="0 0 .3"><joint/>'
        '<geom size=".1"/></body></body></worldbody></mujoco>'
    )
    m.opt.timestep = 0.0123
    d = mujoco.MjData(m)
    words_m = (ctypes.c_int64 * (max(v for k, v in out.items() if k[0] == "m") + 1)).from_address(
        m._address
    )
    words_d = (ctypes.c_int64 * (max(v for k, v in out.items() if k[0] == "d") + 1)).from_address(
        d._address
    )
    expect_m = {
        "nq": m.nq, "nv": m.nv, "nbody": m.nbody, "njnt": m.njnt, "nnumeric": m.nnumeric,
        "nnumericdata": m.nnumericdata, "nuserdata": m.nuserdata,
        "body_parentid": m.body_parentid.ctypes.data, "dof_bodyid": m.dof_bodyid.ctypes.data,
        "numeric_adr": m.numeric_adr.ctypes.data, "numeric_size": m.numeric_size.ctypes.data,
        "numeric_data": m.numeric_data.ctypes.data,
    }  # fmt: skip
    for field, value in expect_m.items():
        if words_m[out[f"m_{field}"]] != value:
            raise RuntimeError(f"mjModel.{field} is not at word {out[f'm_{field}']}")
    step = ctypes.c_double.from_address(m._address + 8 * out["m_timestep"]).value
    if step != m.opt.timestep:
        raise RuntimeError(f"mjModel.opt.timestep is not at word {out['m_timestep']}")
    for field in DATA_FIELDS:
        if words_d[out[f"d_{field}"]] != getattr(d, field).ctypes.data:
            raise RuntimeError(f"mjData.{field} is not at word {out[f'd_{field}']}")
