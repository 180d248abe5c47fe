"""Campaign files: reading, validation against the FMUs' modelDescription.xml, and the cases.

A campaign file (TOML, read with `tomllib`) is validated as a whole before anything runs; every
problem is reported with the key it concerns (`parameters.stiffness.low: expected a number, got
"abc"`), and an unknown FMU variable is reported with the FMU's own list of variables. Start values,
variable types and the default experiment come from the FMUs' modelDescription.xml, never from
numbers typed into this package.

The cases are a pure function of the campaign: case i is draw r = i // (grid points × explicit
cases) of the random parameters (each parameter's draw comes from its own random stream, seeded by
(seed, r, the parameter's name)), combined with one grid point and one explicit case. So the same
seed gives the same cases whatever runs them, and the first k·(grid × explicit) cases of a campaign
with more runs are the cases of the campaign with k runs.
"""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
import itertools
import json
import math
import os
import pathlib
import re
import tomllib
import zlib
from typing import Any

SERVICER = "servicer"
TARGET = "target"
SERVICER_NAME = "FreeFloatingServicer"
TARGET_NAME = "TumblingTarget"
RESERVED_COLUMNS = ("case", "status", "error", "t_end", "wall_time_s", "worker")
DISTRIBUTIONS = ("grid", "uniform", "normal", "log-uniform")
REDUCTIONS = ("max", "min", "max-abs", "final", "mean", "rms", "crossing")
WINDOW_EPS = 1e-9  # s: communication points within 1 ns of a window end are inside (k·h rounds)
TOP_KEYS = {
    "name", "description", "fmu", "stop_time", "step", "seed", "runs", "start", "parameters", "cases",
    "metrics", "target",
}


class CampaignError(Exception):
    """An invalid campaign: `errors` lists every problem as "key: message"."""

    def __init__(self, errors: list[str], source: str | None = None):
        self.errors = list(errors)
        self.source = source
        head = f"invalid campaign {source}" if source else "invalid campaign"
        super().__init__(head + ":\n" + "\n".join(f"  - {e}" for e in self.errors))


# ----------------------------------------------------------------------------- FMU facts


@dataclasses.dataclass(frozen=True)
class Variable:
    name: str
    type: str  # Real, Integer, Boolean, String, Enumeration
    causality: str
    variability: str
    start: Any  # parsed start value, or None
    min: float | None
    max: float | None
    unit: str | None


@dataclasses.dataclass
class FmuInfo:
    """What the client needs of one FMU: its file, content hash and variables."""

    path: pathlib.Path
    sha256: str
    model_name: str
    variables: dict[str, Variable]
    stop_time: float | None
    step_size: float | None

    def settable(self, name: str) -> bool:
        v = self.variables[name]
        return v.causality in ("parameter", "input") and v.variability != "constant"

    def listing(self, which: str = "settable") -> str:
        """The FMU's variables, arrays folded (`joint.stiffness[1..7]`), as one line per causality."""
        groups: dict[str, list[str]] = {}
        for v in self.variables.values():
            if which == "settable" and not self.settable(v.name):
                continue
            groups.setdefault(v.causality, []).append(v.name)
        parts = []
        for causality, names in groups.items():
            parts.append(f"{causality}: " + ", ".join(fold_names(names)))
        return "; ".join(parts)

    def array(self, prefix: str) -> list[str]:
        """`prefix[1]`, `prefix[2]`, … as declared, or [] when there is no such array."""
        pat = re.compile(re.escape(prefix) + r"\[(\d+)\]$")
        found = sorted((int(m.group(1)), n) for n in self.variables if (m := pat.match(n)))
        return [n for _, n in found]


def fold_names(names: list[str]) -> list[str]:
    """["a[1]", "a[2]", "b"] -> ["a[1..2]", "b"] (order kept)."""
    out: list[str] = []
    seen: dict[str, int] = {}
    for n in names:
        m = re.match(r"(.*)\[(\d+)\]$", n)
        if m:
            base = m.group(1)
            if base in seen:
                i = seen[base]
                lo = out[i].rsplit("[", 1)[-1].rstrip("]").split("..")[0]
                out[i] = f"{base}[{lo}..{m.group(2)}]"
                continue
            seen[base] = len(out)
            out.append(f"{base}[{m.group(2)}]")
        else:
            out.append(n)
    return out


def _parse_start(v) -> Any:
    s = v.start
    if s is None:
        return None
    try:
        if v.type == "Real":
            return float(s)
        if v.type in ("Integer", "Enumeration"):
            return int(s)
        if v.type == "Boolean":
            return s in ("true", "1", True)
        return str(s)
    except (TypeError, ValueError):
        return None


def _opt_float(x):
    try:
        return None if x is None else float(x)
    except (TypeError, ValueError):
        return None


def file_sha256(path: pathlib.Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


_INFO_CACHE: dict[tuple[str, str], FmuInfo] = {}


def read_fmu_info(path: pathlib.Path) -> FmuInfo:
    from fmpy import read_model_description

    path = pathlib.Path(path).resolve()
    sha = file_sha256(path)
    key = (str(path), sha)
    if key not in _INFO_CACHE:
        md = read_model_description(str(path))
        variables = {
            v.name: Variable(v.name, v.type, v.causality, v.variability, _parse_start(v), _opt_float(v.min), _opt_float(v.max), v.unit)
            for v in md.modelVariables
        }
        de = md.defaultExperiment
        _INFO_CACHE[key] = FmuInfo(
            path, sha, md.modelName, variables,
            _opt_float(de.stopTime) if de else None, _opt_float(de.stepSize) if de else None,
        )
    return _INFO_CACHE[key]


def repo_root(start: pathlib.Path) -> pathlib.Path | None:
    for d in [start, *start.parents]:
        if (d / "Cargo.toml").is_file() and (d / "campaign").is_dir():
            return d
    return None


def packaged_fmu_dir(base: pathlib.Path) -> pathlib.Path:
    """Where `cargo run --release -p fmu-build` writes the FMUs: `$CARGO_TARGET_DIR/fmu` (relative
    to the repository) or `target/fmu` of the repository holding `base`, else of the current
    folder's repository, else of the repository this package is installed from (editable)."""
    here = pathlib.Path(__file__).resolve().parent
    root = repo_root(base.resolve()) or repo_root(pathlib.Path.cwd()) or repo_root(here) or pathlib.Path.cwd()
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", root / "target"))
    if not target.is_absolute():
        target = root / target
    return target / "fmu"


# ----------------------------------------------------------------------------- expressions


_TOKEN = re.compile(
    r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_][\w.:]*(?:\[\d+\])?)|(?P<op>[-+*/()]))"
)


def _tokens(text: str) -> list[tuple[str, str]]:
    pos, out = 0, []
    text = text.rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError(f"cannot read {text[pos:].strip()!r} in {text!r}")
        pos = m.end()
        kind = m.lastgroup
        out.append((kind, m.group(kind)))
    return out


def parse_expression(text: str):
    """A window end: a number, a start value's name, or + - * / ( ) of those. Returns (tree, names)."""
    toks = _tokens(text)
    names: list[str] = []
    i = 0

    def peek():
        return toks[i] if i < len(toks) else (None, None)

    def take():
        nonlocal i
        i += 1
        return toks[i - 1]

    def atom():
        k, v = peek()
        if k == "num":
            take()
            return ("num", float(v))
        if k == "name":
            take()
            names.append(v)
            return ("name", v)
        if v == "(":
            take()
            e = expr()
            if peek()[1] != ")":
                raise ValueError(f"missing ')' in {text!r}")
            take()
            return e
        if v == "-":
            take()
            return ("neg", atom())
        raise ValueError(f"expected a number or a name in {text!r}")

    def term():
        e = atom()
        while peek()[1] in ("*", "/"):
            op = take()[1]
            e = (op, e, atom())
        return e

    def expr():
        e = term()
        while peek()[1] in ("+", "-"):
            op = take()[1]
            e = (op, e, term())
        return e

    tree = expr()
    if i != len(toks):
        raise ValueError(f"unexpected {toks[i][1]!r} in {text!r}")
    return tree, names


def eval_expression(tree, values: dict[str, float]) -> float:
    k = tree[0]
    if k == "num":
        return tree[1]
    if k == "name":
        return float(values[tree[1]])
    if k == "neg":
        return -eval_expression(tree[1], values)
    a, b = eval_expression(tree[1], values), eval_expression(tree[2], values)
    return {"+": a + b, "-": a - b, "*": a * b, "/": a / b if b != 0 else math.nan}[k]


# ----------------------------------------------------------------------------- the campaign


@dataclasses.dataclass
class Parameter:
    name: str
    distribution: str
    variables: list[tuple[str, str]]  # (instance, FMU variable)
    relative: bool = False
    values: list | None = None  # grid
    low: float | None = None
    high: float | None = None
    mean: float | None = None
    std: float | None = None

    @property
    def random(self) -> bool:
        return self.distribution != "grid"

    def draw(self, seed: int, r: int) -> float:
        import numpy as np

        ss = np.random.SeedSequence(entropy=seed, spawn_key=(r, zlib.crc32(self.name.encode())))
        rng = np.random.default_rng(ss)
        if self.distribution == "uniform":
            return float(rng.uniform(self.low, self.high))
        if self.distribution == "log-uniform":
            return float(math.exp(rng.uniform(math.log(self.low), math.log(self.high))))
        lo = -math.inf if self.low is None else self.low
        hi = math.inf if self.high is None else self.high
        for _ in range(10_000):  # truncated normal by rejection (validated: the interval is not negligible)
            x = float(rng.normal(self.mean, self.std))
            if lo <= x <= hi:
                return x
        raise RuntimeError(f"parameter {self.name}: no draw inside [{lo}, {hi}] in 10000 tries")


@dataclasses.dataclass
class Signal:
    text: str
    kind: str  # scalar, norm, norm-diff, angle
    refs: list[list[tuple[str, str]]]  # per operand: the (instance, variable) elements


@dataclasses.dataclass
class Metric:
    name: str
    signal: Signal
    reduce: str
    window: tuple | None = None  # (tree0, tree1) expressions
    window_text: tuple | None = None
    threshold: float | None = None
    direction: str = "up"
    occurrence: str = "first"
    scale: float = 1.0


@dataclasses.dataclass
class Campaign:
    name: str
    description: str
    source: str | None
    fmus: dict[str, FmuInfo]
    stop_time: float
    step: float
    seed: int
    runs: int
    start: dict[tuple[str, str], Any]
    parameters: list[Parameter]
    cases: list[dict]  # explicit cases: {"columns": {...}, "start": {(inst, var): value}}
    metrics: list[Metric]
    connections: list[tuple[str, str, str, str]]  # (src inst, src var, dst inst, dst var)
    raw: dict  # the validated file as read (for the fingerprint)

    # -------------------------------------------------------------- cases

    @property
    def grid(self) -> list[Parameter]:
        return [p for p in self.parameters if not p.random]

    @property
    def random_parameters(self) -> list[Parameter]:
        return [p for p in self.parameters if p.random]

    @property
    def grid_points(self) -> list[tuple]:
        return list(itertools.product(*[p.values for p in self.grid])) if self.grid else [()]

    @property
    def cases_per_run(self) -> int:
        return len(self.grid_points) * max(1, len(self.cases))

    @property
    def n_cases(self) -> int:
        return self.runs * self.cases_per_run

    @property
    def input_columns(self) -> list[str]:
        cols = [p.name for p in self.parameters]
        for c in self.cases:
            for k in c["columns"]:
                if k not in cols:
                    cols.append(k)
        return cols

    def case_inputs(self, i: int) -> dict:
        """The table's input columns of case i (parameter values: factors where `relative`)."""
        per = self.cases_per_run
        r, rest = divmod(i, per)
        ne = max(1, len(self.cases))
        g, e = divmod(rest, ne)
        row = {}
        point = self.grid_points[g]
        gi = 0
        for p in self.parameters:
            if p.random:
                row[p.name] = p.draw(self.seed, r)
            else:
                row[p.name] = point[gi]
                gi += 1
        if self.cases:
            for k in self.input_columns:
                if k not in row:
                    row[k] = self.cases[e]["columns"].get(k)
        return row

    def case_start(self, i: int, inputs: dict | None = None) -> dict[tuple[str, str], Any]:
        inputs = self.case_inputs(i) if inputs is None else inputs
        sv = dict(self.start)
        for p in self.parameters:
            x = inputs[p.name]
            for inst, var in p.variables:
                v = self.fmus[inst].variables[var]
                sv[(inst, var)] = _typed(v, x * v.start if p.relative else x)
        if self.cases:
            e = i % max(1, len(self.cases))
            sv.update(self.cases[e]["start"])
        return sv

    def case_spec(self, i: int) -> dict:
        """Everything a worker needs for case i, as plain data."""
        inputs = self.case_inputs(i)
        sv = self.case_start(i, inputs)
        starts: dict[str, list] = {k: [] for k in self.fmus}
        for (inst, var), value in sv.items():
            starts[inst].append((var, self.fmus[inst].variables[var].type, value))
        record: dict[str, list[str]] = {k: [] for k in self.fmus}
        for m in self.metrics:
            for operand in m.signal.refs:
                for inst, var in operand:
                    if var not in record[inst]:
                        record[inst].append(var)
        values = self.window_values(sv)
        metrics = []
        for m in self.metrics:
            t0, t1 = (0.0, self.stop_time) if m.window is None else (eval_expression(m.window[0], values), eval_expression(m.window[1], values))
            metrics.append(dict(
                name=m.name, kind=m.signal.kind, refs=m.signal.refs, reduce=m.reduce, t0=t0, t1=t1,
                threshold=m.threshold, direction=m.direction, occurrence=m.occurrence, scale=m.scale,
            ))
        return dict(
            case=i, inputs=inputs, stop_time=self.stop_time, step=self.step,
            fmus={k: dict(sha256=f.sha256, model=f.model_name) for k, f in self.fmus.items()},
            start=starts, record=record, connections=self.connections, metrics=metrics,
        )

    def window_values(self, sv: dict) -> dict[str, float]:
        """Names a window end may use: every numeric start value (the case's, else the FMU's), by
        its name (servicer) or `target:name`, and `stop_time`."""
        vals: dict[str, float] = {"stop_time": self.stop_time}
        for inst, f in self.fmus.items():
            for n, v in f.variables.items():
                x = sv.get((inst, n), v.start)
                if isinstance(x, (int, float)) and not isinstance(x, bool) or isinstance(x, bool):
                    vals[n if inst == SERVICER else f"{inst}:{n}"] = float(x)
        return vals

    def fingerprint(self) -> str:
        """Identifies the cases and what is computed of them; `runs` is left out (more runs only add
        cases), and so is the description."""
        raw = {k: v for k, v in self.raw.items() if k not in ("runs", "description")}
        blob = json.dumps(dict(raw=raw, fmus={k: f.sha256 for k, f in self.fmus.items()}, stop=self.stop_time, step=self.step), sort_keys=True, default=str)
        return hashlib.sha256(blob.encode()).hexdigest()[:16]


def _typed(v: Variable, x):
    if v.type == "Real":
        return float(x)
    if v.type in ("Integer", "Enumeration"):
        return int(x)
    if v.type == "Boolean":
        return bool(x)
    return str(x)


# ----------------------------------------------------------------------------- loading


def load(path, runs: int | None = None, fmu_dir: pathlib.Path | None = None) -> Campaign:
    path = pathlib.Path(path)
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except FileNotFoundError:
        raise CampaignError([f"no such file: {path}"], str(path)) from None
    except tomllib.TOMLDecodeError as e:
        raise CampaignError([f"not valid TOML: {e}"], str(path)) from None
    return from_dict(data, base_dir=path.parent, source=str(path), runs=runs, fmu_dir=fmu_dir, default_name=path.stem)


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


def _resolve_fmu(ch: _Checker, key: str, value, base_dir: pathlib.Path, default_name: str, fmu_dir) -> FmuInfo | None:
    if value is None:
        p = (pathlib.Path(fmu_dir) if fmu_dir else packaged_fmu_dir(base_dir)) / f"{default_name}.fmu"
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
        return read_fmu_info(p)
    except Exception as e:  # not a zip, no modelDescription.xml, ...
        ch.err(key, f"cannot read {p} as an FMU: {e}")
        return None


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
            ch.err(key, f"{bad[0]} is {f.variables[bad[0]].type}: signals and connections are read with fmi2GetReal, use Real variables")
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


def from_dict(
    data: dict, base_dir=".", source: str | None = None, runs: int | None = None, fmu_dir=None, default_name="campaign"
) -> Campaign:
    """Validate a campaign given as a dict (the TOML file's content) and build it. Raises
    CampaignError listing every problem."""
    base_dir = pathlib.Path(base_dir)
    ch = _Checker()
    if not isinstance(data, dict):
        raise CampaignError(["expected a table at the top level"], source)
    ch.unknown_keys("", data, TOP_KEYS)

    name = data.get("name", default_name)
    if ch.string("name", name) and not re.fullmatch(r"[\w.+-]+", name):
        ch.err("name", f"use letters, digits and . _ + - only (it names files), got {_fmt(name)}")
    description = data.get("description", "")
    ch.string("description", description)

    fmus: dict[str, FmuInfo] = {}
    srv = _resolve_fmu(ch, "fmu", data.get("fmu"), base_dir, SERVICER_NAME, fmu_dir)
    if srv is None:
        raise CampaignError(ch.errors, source)
    fmus[SERVICER] = srv

    target_tab = None
    if "target" in data:
        target_tab = ch.table("target", data["target"])
        ch.unknown_keys("target", target_tab, {"fmu", "start", "connections"})
        tgt = _resolve_fmu(ch, "target.fmu", target_tab.get("fmu"), base_dir, TARGET_NAME, fmu_dir)
        if tgt is None:
            raise CampaignError(ch.errors, source)
        fmus[TARGET] = tgt

    stop_time = ch.number("stop_time", data.get("stop_time", srv.stop_time), positive=True)
    step = ch.number("step", data.get("step", srv.step_size), positive=True)
    if stop_time and step:
        n = stop_time / step
        if abs(n - round(n)) > 1e-9 * max(1.0, n):
            ch.err("step", f"stop_time = {stop_time:g} s is not a whole number of steps of {step:g} s")
    seed = ch.integer("seed", data.get("seed", 0), minimum=0)
    runs_file = data.get("runs", 1)
    ch.integer("runs", runs_file, minimum=1)
    if runs is not None:
        ch.integer("--runs", runs, minimum=1)
    else:
        runs = runs_file

    # fixed start values
    start: dict[tuple[str, str], Any] = {}
    set_by: dict[tuple[str, str], str] = {}

    def fix(key, name, value):
        for inst, var in _check_variable(ch, key, name, fmus):
            if _check_value(ch, key, fmus[inst].variables[var], value):
                if (inst, var) in set_by:
                    ch.err(key, f"{var} is already set by {set_by[(inst, var)]}")
                    continue
                start[(inst, var)] = _typed(fmus[inst].variables[var], value)
                set_by[(inst, var)] = key

    for k, v in ch.table("start", data.get("start", {})).items():
        fix(_key("start", k), k, v)
    if target_tab is not None:
        for k, v in ch.table("target.start", target_tab.get("start", {})).items():
            fix(_key("target.start", k), f"{TARGET}:{k}", v)

    # parameters
    parameters: list[Parameter] = []
    for pname, ptab in ch.table("parameters", data.get("parameters", {})).items():
        key = _key("parameters", pname)
        if not isinstance(ptab, dict):
            ch.err(key, f"expected a table (distribution = ..., ...), got {_fmt(ptab)}")
            continue
        dist = ptab.get("distribution", "grid" if "values" in ptab else None)
        if dist is None:
            ch.err(_key(key, "distribution"), f"missing: one of {', '.join(DISTRIBUTIONS)}")
            continue
        if ch.string(_key(key, "distribution"), dist, DISTRIBUTIONS) is None:
            continue
        allowed = {"distribution", "variables", "relative"} | {
            "grid": {"values"}, "uniform": {"low", "high"}, "log-uniform": {"low", "high"}, "normal": {"mean", "std", "low", "high"}
        }[dist]
        ch.unknown_keys(key, ptab, allowed)
        names = ptab.get("variables", [pname])
        if isinstance(names, str):
            names = [names]
        if not isinstance(names, list) or not names:
            ch.err(_key(key, "variables"), f"expected a list of variable names, got {_fmt(names)}")
            continue
        variables = []
        for j, n in enumerate(names):
            variables += _check_variable(ch, _key(key, "variables", j + 1) if "variables" in ptab else key, n, fmus)
        relative = ptab.get("relative", False)
        if not isinstance(relative, bool):
            ch.err(_key(key, "relative"), f"expected true or false, got {_fmt(relative)}")
            relative = False
        p = Parameter(pname, dist, variables, relative)
        n_err = len(ch.errors)
        if dist == "grid":
            vals = ptab.get("values")
            if not isinstance(vals, list) or not vals:
                ch.err(_key(key, "values"), f"expected a non-empty array, got {_fmt(vals) if vals is not None else 'nothing'}")
            else:
                p.values = vals
                for j, x in enumerate(vals):
                    for inst, var in variables:
                        v = fmus[inst].variables[var]
                        if relative:
                            ch.number(_key(key, "values", j + 1), x)
                        else:
                            _check_value(ch, _key(key, "values", j + 1), v, x)
        else:
            if dist == "normal":
                p.mean = ch.number(_key(key, "mean"), ptab.get("mean"))
                p.std = ch.number(_key(key, "std"), ptab.get("std"), positive=True)
                p.low = ch.number(_key(key, "low"), ptab.get("low"), allow_none=True)
                p.high = ch.number(_key(key, "high"), ptab.get("high"), allow_none=True)
                if None not in (p.mean, p.std) and len(ch.errors) == n_err:
                    lo = -math.inf if p.low is None else p.low
                    hi = math.inf if p.high is None else p.high
                    mass = 0.5 * (math.erf((hi - p.mean) / (p.std * math.sqrt(2))) - math.erf((lo - p.mean) / (p.std * math.sqrt(2))))
                    if not mass > 1e-3:
                        ch.err(key, f"[low, high] = [{lo:g}, {hi:g}] holds {mass:.1e} of the normal({p.mean:g}, {p.std:g}): widen it")
            else:
                p.low = ch.number(_key(key, "low"), ptab.get("low"), positive=dist == "log-uniform")
                p.high = ch.number(_key(key, "high"), ptab.get("high"), positive=dist == "log-uniform")
            if p.low is not None and p.high is not None and not p.low < p.high:
                ch.err(_key(key, "high"), f"expected high > low = {p.low:g}, got {p.high:g}")
            for inst, var in variables:
                v = fmus[inst].variables[var]
                if v.type != "Real":
                    ch.err(key, f"{var} is {v.type}: a {dist} distribution draws real numbers; use a grid")
        if relative:
            for inst, var in variables:
                v = fmus[inst].variables[var]
                if v.type != "Real" or not isinstance(v.start, float):
                    ch.err(_key(key, "relative"), f"{var} has no real start value in modelDescription.xml to be relative to")
        for iv in variables:
            if iv in set_by:
                ch.err(key, f"{iv[1]} is already set by {set_by[iv]}")
            else:
                set_by[iv] = key
        if pname in RESERVED_COLUMNS:
            ch.err(key, f"{pname!r} is a reserved column name ({', '.join(RESERVED_COLUMNS)})")
        parameters.append(p)
    if runs is not None and runs > 1 and not any(p.random for p in parameters):
        ch.err("runs" if "runs" in data else "--runs", f"{runs} runs would repeat identical cases: no parameter is random")

    # explicit cases
    cases: list[dict] = []
    raw_cases = data.get("cases", [])
    if not isinstance(raw_cases, list):
        ch.err("cases", f"expected an array of tables ([[cases]]), got {_fmt(raw_cases)}")
        raw_cases = []
    for j, c in enumerate(raw_cases):
        key = _key("cases", j + 1)
        if not isinstance(c, dict):
            ch.err(key, f"expected a table, got {_fmt(c)}")
            continue
        cols, sv = {}, {}
        for k, v in c.items():
            if k == "start":
                for sk, sx in ch.table(_key(key, "start"), v).items():
                    for inst, var in _check_variable(ch, _key(key, "start", sk), sk, fmus):
                        if _check_value(ch, _key(key, "start", sk), fmus[inst].variables[var], sx):
                            if (inst, var) in set_by:
                                ch.err(_key(key, "start", sk), f"{var} is already set by {set_by[(inst, var)]}")
                            sv[(inst, var)] = _typed(fmus[inst].variables[var], sx)
            elif isinstance(v, (int, float, str, bool)):
                if k in RESERVED_COLUMNS or any(p.name == k for p in parameters):
                    ch.err(_key(key, k), f"{k!r} is a reserved or parameter column name")
                cols[k] = v
            else:
                ch.err(_key(key, k), f"expected a number, string or boolean column value (or the `start` table), got {_fmt(v)}")
        cases.append(dict(columns=cols, start=sv))

    # connections (target outputs -> servicer inputs)
    connections = []
    if TARGET in fmus:
        tgt = fmus[TARGET]
        conn = target_tab.get("connections")
        if conn is None:
            # as examples/mission.ssd: every output grasp.X of the target drives the input target.X
            for n, v in tgt.variables.items():
                if v.causality == "output" and n.startswith("grasp."):
                    dst = "target." + n[len("grasp."):]
                    if dst in srv.variables and srv.variables[dst].causality == "input":
                        connections.append((TARGET, n, SERVICER, dst))
            if not connections:
                ch.err("target.connections", f"no output grasp.X of {tgt.model_name} matches an input target.X of {srv.model_name}: give the connections")
        else:
            for k, v in ch.table("target.connections", conn).items():
                key = _key("target.connections", k)
                src = _check_variable(ch, key, f"{TARGET}:{k}", fmus, settable=False)
                dst = _check_variable(ch, key, v, fmus, settable=False) if isinstance(v, str) else []
                if not isinstance(v, str):
                    ch.err(key, f"expected the name of a servicer input, got {_fmt(v)}")
                if src and dst:
                    if tgt.variables[src[0][1]].causality != "output":
                        ch.err(key, f"{k} is not an output of {tgt.model_name}")
                    elif srv.variables[dst[0][1]].causality != "input":
                        ch.err(key, f"{v} is not an input of {srv.model_name}")
                    else:
                        connections.append((TARGET, src[0][1], SERVICER, dst[0][1]))
        if "trajectory" in srv.variables:
            traj = start.get((SERVICER, "trajectory"), srv.variables["trajectory"].start)
            if traj != 0 and (SERVICER, "trajectory") not in set_by:
                ch.err("start.trajectory", f"with a [target] the servicer must follow its inputs: set trajectory = 0 (the FMU's default is {traj})")
        for _, _, _, dst in connections:
            if (SERVICER, dst) in set_by:
                ch.err(set_by[(SERVICER, dst)], f"{dst} is driven by the target through a connection")

    # metrics
    metrics: list[Metric] = []
    mtab = ch.table("metrics", data.get("metrics", {}))
    if not mtab:
        ch.err("metrics", "missing: at least one [metrics.NAME] table (signal = ..., reduce = ...)")
    columns = set(p.name for p in parameters) | {k for c in cases for k in c["columns"]}
    for mname, m in mtab.items():
        key = _key("metrics", mname)
        if not isinstance(m, dict):
            ch.err(key, f"expected a table (signal = ..., reduce = ...), got {_fmt(m)}")
            continue
        ch.unknown_keys(key, m, {"signal", "reduce", "window", "threshold", "direction", "occurrence", "scale"})
        if mname in RESERVED_COLUMNS or mname in columns:
            ch.err(key, f"{mname!r} is already a column (reserved or an input)")
        sig = _parse_signal(ch, _key(key, "signal"), m.get("signal"), fmus)
        red = ch.string(_key(key, "reduce"), m.get("reduce"), REDUCTIONS) if "reduce" in m else ch.err(_key(key, "reduce"), f"missing: one of {', '.join(REDUCTIONS)}")
        metric = Metric(mname, sig, red or "max")
        if "window" in m:
            w = m["window"]
            if not (isinstance(w, list) and len(w) == 2):
                ch.err(_key(key, "window"), f"expected [start, end] (numbers or expressions of start values), got {_fmt(w)}")
            else:
                trees = []
                for j, end in enumerate(w):
                    k2 = _key(key, "window", j + 1)
                    if isinstance(end, bool) or not isinstance(end, (int, float, str)):
                        ch.err(k2, f"expected a number or an expression like \"maneuver.start + maneuver.duration\", got {_fmt(end)}")
                        continue
                    try:
                        tree, names = parse_expression(str(end))
                    except ValueError as e:
                        ch.err(k2, str(e))
                        continue
                    for n in names:
                        inst, var = _qualify(n, fmus)
                        if n != "stop_time" and (inst not in fmus or var not in fmus[inst].variables):
                            _check_variable(ch, k2, n, fmus, settable=True)
                    trees.append(tree)
                if len(trees) == 2:
                    metric.window = tuple(trees)
                    metric.window_text = tuple(str(x) for x in w)
        if red == "crossing":
            metric.threshold = ch.number(_key(key, "threshold"), m.get("threshold"))
            metric.direction = ch.string(_key(key, "direction"), m.get("direction", "up"), ("up", "down", "any")) or "up"
            metric.occurrence = ch.string(_key(key, "occurrence"), m.get("occurrence", "first"), ("first", "last")) or "first"
        else:
            for k in ("threshold", "direction", "occurrence"):
                if k in m:
                    ch.err(_key(key, k), f"only for reduce = \"crossing\" (this metric is {red!r})")
        if "scale" in m:
            metric.scale = ch.number(_key(key, "scale"), m["scale"]) or 1.0
        metrics.append(metric)

    if ch.errors:
        raise CampaignError(ch.errors, source)

    camp = Campaign(
        name=name, description=description, source=source, fmus=fmus, stop_time=stop_time, step=step, seed=seed,
        runs=runs, start=start, parameters=parameters, cases=cases, metrics=metrics, connections=connections, raw=data,
    )
    # windows evaluated on the FMU defaults: unknown names were reported above; here the values
    wv = camp.window_values(dict(start))
    for m in metrics:
        if m.window:
            t0, t1 = (eval_expression(t, wv) for t in m.window)
            if not (0 <= t0 <= t1 <= stop_time + WINDOW_EPS):
                ch.err(_key("metrics", m.name, "window"), f"{list(m.window_text)} is [{t0:g}, {t1:g}] s with the FMU's start values: expected 0 ≤ start ≤ end ≤ stop_time = {stop_time:g}")
    if ch.errors:
        raise CampaignError(ch.errors, source)
    return camp
