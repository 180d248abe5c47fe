"""The checks of a campaign file's values: every problem is collected as "key: message", with the
FMU's own list of variables where a name is unknown."""

from __future__ import annotations

import difflib
import json
import math
import pathlib
import re

from .campaign import Signal
from .common import SERVICER, TARGET
from .fmu import FmuInfo, Variable, packaged_fmu_dir, read_fmu_info

def _fmt(x) -> str:
    if isinstance(x, str):
        return json.dumps(x)
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, dict):
        return "a table"
    if isinstance(x, list):
        return "an array"
    return repr(x)


def _key(*parts) -> str:
    out = ""
    for p in parts:
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += ("." if out else "") + str(p)
    return out


class _Checker:
    def __init__(self):
        self.errors: list[str] = []

    def err(self, key: str, msg: str):
        self.errors.append(f"{key}: {msg}")

    def number(self, key, x, positive=False, allow_none=False):
        if x is None and allow_none:
            return None
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            self.err(key, f"expected a number, got {_fmt(x)}")
            return None
        x = float(x)
        if not math.isfinite(x):
            self.err(key, f"expected a finite number, got {x}")
            return None
        if positive and x <= 0:
            self.err(key, f"expected a number > 0, got {x:g}")
            return None
        return x

    def integer(self, key, x, minimum=None):
        if isinstance(x, bool) or not isinstance(x, int):
            self.err(key, f"expected an integer, got {_fmt(x)}")
            return None
        if minimum is not None and x < minimum:
            self.err(key, f"expected an integer ≥ {minimum}, got {x}")
            return None
        return x

    def string(self, key, x, choices=None):
        if not isinstance(x, str):
            self.err(key, f"expected a string, got {_fmt(x)}")
            return None
        if choices and x not in choices:
            self.err(key, f"expected one of {', '.join(choices)}, got {_fmt(x)}")
            return None
        return x

    def table(self, key, x):
        if not isinstance(x, dict):
            self.err(key, f"expected a table, got {_fmt(x)}")
            return {}
        return x

    def unknown_keys(self, key, table: dict, allowed):
        for k in table:
            if k not in allowed:
                hint = difflib.get_close_matches(k, list(allowed), 1)
                self.err(_key(key, k) if key else k, "unknown key" + (f" (did you mean {hint[0]!r}?)" if hint else f"; known keys: {', '.join(sorted(allowed))}"))


def _resolve_fmu(ch: _Checker, key: str, value, base_dir: pathlib.Path, default_name: str, fmu_dir, fmi=None) -> FmuInfo | None:
    """The FMU `value` names, else the packaged one (FMI 2.0, or target/fmu/fmi3/ with `fmi = 3`);
    its FMI version is that of its modelDescription.xml, and must be `fmi` when that is given."""
    if value is None:
        d = pathlib.Path(fmu_dir) if fmu_dir else packaged_fmu_dir(base_dir)
        p = (d / "fmi3" if fmi == 3 else d) / f"{default_name}.fmu"
        if not p.is_file():
            ch.err(key, f"the packaged {default_name}.fmu is not at {p}: run `cargo run --release -p fmu-build` first, or give `{key}`")
            return None
    else:
        if ch.string(key, value) is None:
            return None
        p = pathlib.Path(value)
        if not p.is_absolute():
            p = base_dir / p
        if not p.is_file():
            ch.err(key, f"no FMU at {p}")
            return None
    try:
        info = read_fmu_info(p)
    except Exception as e:  # not a zip, no modelDescription.xml, ...
        ch.err(key, f"cannot read {p} as an FMU: {e}")
        return None
    if fmi is not None and info.fmi != fmi:
        ch.err(key, f"{p} is an FMI {info.fmi}.0 FMU, but the campaign says fmi = {fmi}")
        return None
    return info


def _qualify(name: str, fmus: dict) -> tuple[str, str]:
    if ":" in name:
        inst, var = name.split(":", 1)
        return inst, var
    return SERVICER, name


def _check_variable(ch: _Checker, key: str, name: str, fmus: dict, settable=True, allow_array=False) -> list[tuple[str, str]]:
    """Resolve a (possibly `target:`-qualified) name, `x[*]` pattern or array prefix to (inst, var) elements."""
    if not isinstance(name, str):
        ch.err(key, f"expected a variable name, got {_fmt(name)}")
        return []
    inst, var = _qualify(name, fmus)
    if inst not in fmus:
        if inst == TARGET:
            ch.err(key, f"{name!r} names the target FMU, but the campaign has no [target] table")
        else:
            ch.err(key, f"unknown FMU {inst!r} in {name!r} (known: {', '.join(fmus)})")
        return []
    f = fmus[inst]
    if var.endswith("[*]"):
        names = f.array(var[:-3])
    elif var in f.variables:
        names = [var]
    elif allow_array and f.array(var):
        names = f.array(var)
    else:
        names = []
    if not names:
        close = difflib.get_close_matches(var, list(f.variables), 3)
        hint = f" (did you mean {', '.join(repr(c) for c in close)}?)" if close else ""
        ch.err(key, f"{f.model_name} has no variable {var!r}{hint}. Its variables (modelDescription.xml): {f.listing('all' if not settable else 'settable')}")
        return []
    if not settable:
        bad = [n for n in names if f.variables[n].type != "Real"]
        if bad:
            ch.err(key, f"{bad[0]} is {f.variables[bad[0]].type}: signals and connections are read with fmi2GetReal / fmi3GetFloat64, use Real variables")
            return []
    if settable:
        bad = [n for n in names if not f.settable(n)]
        if bad:
            v = f.variables[bad[0]]
            ch.err(key, f"{bad[0]} is {'an' if v.causality[0] in 'aeiou' else 'a'} {v.causality} of {f.model_name}: only parameters and inputs take start values. Those are: {f.listing('settable')}")
            return []
    return [(inst, n) for n in names]


def _check_value(ch: _Checker, key: str, v: Variable, x) -> bool:
    t = v.type
    ok = (
        (t == "Real" and isinstance(x, (int, float)) and not isinstance(x, bool))
        or (t in ("Integer", "Enumeration") and isinstance(x, int) and not isinstance(x, bool))
        or (t == "Boolean" and isinstance(x, bool))
        or (t == "String" and isinstance(x, str))
    )
    if not ok:
        want = {"Real": "a number", "Integer": "an integer", "Enumeration": "an integer", "Boolean": "true or false", "String": "a string"}[t]
        ch.err(key, f"{v.name} is {t}: expected {want}, got {_fmt(x)}")
    return ok


def _parse_signal(ch: _Checker, key: str, text, fmus) -> Signal | None:
    if not isinstance(text, str):
        ch.err(key, f"expected a signal like \"q[2]\", \"|error.position|\", \"|ee.position - target:grasp.position|\" or \"angle(ee.orientation, reference.orientation)\", got {_fmt(text)}")
        return None
    s = text.strip()
    m_norm = re.fullmatch(r"\|\s*([^|\s]+)\s*(?:-\s*([^|\s]+)\s*)?\|", s)
    m_angle = re.fullmatch(r"angle\(\s*([^,\s]+)\s*,\s*([^)\s]+)\s*\)", s)
    if m_norm:
        ops = [o for o in m_norm.groups() if o]
        refs = [_check_variable(ch, key, o, fmus, settable=False, allow_array=True) for o in ops]
        if any(not r for r in refs):
            return None
        if len(refs) == 2 and len(refs[0]) != len(refs[1]):
            ch.err(key, f"{ops[0]} has {len(refs[0])} elements and {ops[1]} has {len(refs[1])}: cannot subtract")
            return None
        return Signal(s, "norm" if len(refs) == 1 else "norm-diff", refs)
    if m_angle:
        refs = [_check_variable(ch, key, o, fmus, settable=False, allow_array=True) for o in m_angle.groups()]
        if any(not r for r in refs):
            return None
        for o, r in zip(m_angle.groups(), refs):
            if len(r) != 4:
                ch.err(key, f"angle(): {o} has {len(r)} elements, a quaternion has 4")
                return None
        return Signal(s, "angle", refs)
    if re.fullmatch(r"[A-Za-z_][\w.:]*(?:\[\d+\])?", s):
        refs = _check_variable(ch, key, s, fmus, settable=False)
        if not refs:
            return None
        return Signal(s, "scalar", [refs])
    ch.err(key, f"cannot read signal {text!r}: expected a variable (\"q[2]\"), a norm (\"|error.position|\", \"|a - b|\") or \"angle(q1, q2)\"")
    return None
