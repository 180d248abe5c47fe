"""One name -> (value reference, index, type) resolver for the FMI 2.0 and FMI 3.0 FMUs.

Every user-facing name is the FMI 2.0 scalar name, whichever version the FMU is: `q[2]` is the
FMI 2.0 scalar `q[2]` and element 2 of the FMI 3.0 array `q` (docs/interface.md "FMI 3.0": an
array has the value reference of its first FMI 2.0 element, `<Dimension start="n"/>`, and is set
and read whole). `scalars(md)` lists them, each an `Element`: the value reference of the FMI
variable holding it, its 0-based index in that variable (None for a scalar) and the variable's
size, and its type with the FMI 2.0 names (Real, Integer, Enumeration, Boolean, String) beside
the version's own (Float64, Int64, ...). `Layout` turns a list of names into the value references
of one get/set call and the positions of the names in its values.

`time` (FMI 3.0's independent variable) is left out: FMI 2.0 has no variable of that name.
"""

from __future__ import annotations

import dataclasses
import functools
from typing import Any

# FMI 3.0 type -> the FMI 2.0 type of the same values
_FMI2_TYPE = {"Float64": "Real", "Float32": "Real", "Enumeration": "Enumeration", "Boolean": "Boolean", "String": "String",
              **{t: "Integer" for t in ("Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64")}}


@dataclasses.dataclass(frozen=True)
class Element:
    name: str  # the FMI 2.0 scalar name: "q[2]", "controller"
    vr: int  # value reference of the FMI variable holding it
    index: int | None  # 0-based element of that (FMI 3.0 array) variable, None for a scalar
    size: int  # elements of that variable (1 for a scalar)
    type: str  # Real, Integer, Enumeration, Boolean, String (FMI 2.0's names)
    fmi_type: str  # the version's own: Real/Integer/... (2.0), Float64/Int64/Enumeration/... (3.0)
    variable: Any  # the fmpy ModelVariable
    start: Any  # this element's start value, parsed, or None

    @property
    def causality(self):
        return self.variable.causality

    @property
    def variability(self):
        return self.variable.variability


def fmi_major(md) -> int:
    """2 or 3, from the model description's fmiVersion."""
    return int(str(md.fmiVersion).split(".")[0])


def parse(typ: str, text) -> Any:
    """A start value (a string of the XML, or fmpy's own) as a Python number / bool / string."""
    if text is None:
        return None
    if typ == "Real":
        return float(text)
    if typ in ("Integer", "Enumeration"):
        return int(text)
    if typ == "Boolean":
        return text in (True, "true", "1", 1)
    return text if isinstance(text, str) else str(text)


def _starts(typ: str, v, n: int) -> list:
    """The start values of the n elements of `v` (one, repeated, or n separated by white space)."""
    s = v.start
    if s is None:
        return [None] * n
    if n == 1 and typ == "String":
        return [s]
    parts = str(s).split() if isinstance(s, str) else [s]
    if len(parts) == 1:
        parts = parts * n
    try:
        return [parse(typ, p) for p in parts] if len(parts) == n else [None] * n
    except (TypeError, ValueError):
        return [None] * n


def _elements(md) -> dict[str, Element]:
    three = fmi_major(md) >= 3
    out = {}
    for v in md.modelVariables:
        typ = _FMI2_TYPE.get(v.type, v.type) if three else v.type
        if three and v.causality == "independent":
            continue
        dims = getattr(v, "dimensions", None) or []
        if dims:
            n = 1
            for d in dims:
                n *= int(d.start)
            for i, s in enumerate(_starts(typ, v, n)):
                name = f"{v.name}[{i + 1}]"
                out[name] = Element(name, v.valueReference, i, n, typ, v.type, v, s)
        else:
            out[v.name] = Element(v.name, v.valueReference, None, 1, typ, v.type, v, _starts(typ, v, 1)[0])
    return out


_CACHE: dict[int, tuple[Any, dict]] = {}


def scalars(md) -> dict[str, Element]:
    """{FMI 2.0 name: Element} of every variable of the model description (cached per object)."""
    hit = _CACHE.get(id(md))
    if hit is None or hit[0] is not md:
        hit = _CACHE[id(md)] = (md, _elements(md))
    return hit[1]


def start_values(md) -> dict:
    """{FMI 2.0 name: start value} of every variable that has one."""
    return {n: e.start for n, e in scalars(md).items() if e.start is not None}


@dataclasses.dataclass
class Layout:
    """The one FMI call that gets or sets the elements `names` of one instance: `vrs`, each
    variable once in order of first appearance, hold `n_values` values; the element `names[j]`
    is at `gather[j]` of those, and `gather` is None when that is j (every FMI 2.0 layout, and an
    FMI 3.0 one of whole arrays in their order), so that the call reads or writes the names'
    own buffer."""

    vrs: list[int]
    n_values: int
    gather: list[int] | None

    @classmethod
    def of(cls, elements: list[Element]) -> "Layout":
        offset, vrs, n = {}, [], 0
        for e in elements:
            if e.vr not in offset:
                offset[e.vr] = n
                vrs.append(e.vr)
                n += e.size
        gather = [offset[e.vr] + (e.index or 0) for e in elements]
        return cls(vrs, n, None if gather == list(range(n)) else gather)


@functools.lru_cache(maxsize=None)
def _accessor_names(major: int, typ: str) -> tuple[str, str]:
    if major == 2:
        t = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean", "String": "String"}[typ]
    else:
        t = {"Enumeration": "Int64"}.get(typ, typ)
    return f"get{t}", f"set{t}"


def setter(slave, major: int, e: Element):
    """fmpy's setter of the element's type (setReal / setFloat64, setInteger / setInt64, ...)."""
    return getattr(slave, _accessor_names(major, e.fmi_type)[1])


def getter(slave, major: int, e: Element):
    return getattr(slave, _accessor_names(major, e.fmi_type)[0])


class Writer:
    """Sets elements one by one through fmpy's typed setters. An FMI 3.0 array is set whole: its
    other elements from a shadow, the start values until `live` (the FMU may be read from
    initialization mode on), then the FMU's current values."""

    def __init__(self, slave, md):
        self.slave, self.major, self.el = slave, fmi_major(md), scalars(md)
        self.live = False
        self._shadow: dict[int, list] = {}

    def set(self, name: str, value):
        e = self.el[name]
        if e.index is None:
            setter(self.slave, self.major, e)([e.vr], [value])
            return
        if self.live:
            cur = list(getter(self.slave, self.major, e)([e.vr], nValues=e.size))
        else:
            cur = self._shadow.get(e.vr)
            if cur is None:
                cur = [x.start for x in self.el.values() if x.vr == e.vr]
        cur[e.index] = value
        setter(self.slave, self.major, e)([e.vr], cur)
        self._shadow[e.vr] = cur


def native_start(md, values: dict) -> dict:
    """{FMI 2.0 name: value} as the version's own names: for FMI 3.0 an element sets its array,
    whose other elements keep their start values (fmpy's `simulate_fmu` takes whole arrays)."""
    el = scalars(md)
    if fmi_major(md) < 3:
        return dict(values)
    out: dict = {}
    for name, value in values.items():
        e = el[name]
        if e.index is None:
            out[e.variable.name] = value
        else:
            arr = out.get(e.variable.name)
            if arr is None:
                arr = out[e.variable.name] = [x.start for x in el.values() if x.vr == e.vr]
            arr[e.index] = value
    return out


def native_outputs(md, names) -> list[str]:
    """The version's own names holding `names` (an FMI 3.0 array once)."""
    el = scalars(md)
    return list(dict.fromkeys(el[n].variable.name for n in names))


def by_fmi2_names(md, result, names):
    """fmpy's structured result of an FMI 3.0 run (an array one column of shape (n,)) as one of
    `time` and the FMI 2.0 `names`; an FMI 2.0 result as it is."""
    import numpy as np

    if fmi_major(md) < 3:
        return result
    el = scalars(md)
    cols = {"time": np.asarray(result["time"])}
    for n in names:
        e = el[n]
        v = np.asarray(result[e.variable.name])
        cols[n] = v if e.index is None else v.reshape(len(result), -1)[:, e.index]
    out = np.empty(len(result), dtype=[(k, np.asarray(c).dtype) for k, c in cols.items()])
    for k, c in cols.items():
        out[k] = c
    return out
