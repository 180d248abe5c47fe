"""Reading a campaign file (TOML) or dict: validated as a whole before anything runs, every
problem reported with the key it concerns; defaults, types and the default experiment from the
FMUs' modelDescription.xml."""

from __future__ import annotations

import math
import pathlib
import re
import tomllib
from typing import Any

from .campaign import Campaign, Metric, _typed
from .checks import _check_value, _check_variable, _Checker, _fmt, _key, _parse_signal, _qualify, _resolve_fmu
from .common import (
    DISTRIBUTIONS, REDUCTIONS, RESERVED_COLUMNS, SERVICER, SERVICER_NAME, TARGET, TARGET_NAME, TOP_KEYS, WINDOW_EPS, CampaignError,
)
from .distributions import Parameter
from .expressions import eval_expression, parse_expression
from .fmu import FmuInfo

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
    fmus, target_tab = _fmus(ch, data, base_dir, fmu_dir, source)
    srv = fmus[SERVICER]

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

    start, set_by = _fixed_start(ch, data, target_tab, fmus)
    parameters = [p for pname, ptab in ch.table("parameters", data.get("parameters", {})).items() if (p := _parameter(ch, pname, ptab, fmus, set_by))]
    if runs is not None and runs > 1 and not any(p.random for p in parameters):
        ch.err("runs" if "runs" in data else "--runs", f"{runs} runs would repeat identical cases: no parameter is random")
    cases = _explicit_cases(ch, data, fmus, parameters, set_by)
    connections = _connections(ch, target_tab, fmus, start, set_by) if TARGET in fmus else []
    metrics = _metrics(ch, data, fmus, parameters, cases)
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


def _fmus(ch: _Checker, data: dict, base_dir, fmu_dir, source) -> tuple[dict[str, FmuInfo], dict | None]:
    """The servicer FMU and, with a [target] table, the target's; a missing FMU ends the check."""
    fmus: dict[str, FmuInfo] = {}
    fmi = data.get("fmi")
    if fmi is not None and (isinstance(fmi, bool) or fmi not in (2, 3)):
        ch.err("fmi", f"expected 2 or 3 (the FMI version of the packaged FMUs), got {_fmt(fmi)}")
        raise CampaignError(ch.errors, source)
    srv = _resolve_fmu(ch, "fmu", data.get("fmu"), base_dir, SERVICER_NAME, fmu_dir, fmi)
    if srv is None:
        raise CampaignError(ch.errors, source)
    fmus[SERVICER] = srv
    target_tab = None
    if "target" in data:
        target_tab = ch.table("target", data["target"])
        ch.unknown_keys("target", target_tab, {"fmu", "start", "connections"})
        tgt = _resolve_fmu(ch, "target.fmu", target_tab.get("fmu"), base_dir, TARGET_NAME, fmu_dir, fmi)
        if tgt is None:
            raise CampaignError(ch.errors, source)
        fmus[TARGET] = tgt
    return fmus, target_tab


def _fixed_start(ch: _Checker, data: dict, target_tab, fmus):
    """[start] and [target.start]: {(inst, var): value}, and which key set each variable."""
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
    return start, set_by


def _parameter(ch: _Checker, pname: str, ptab, fmus, set_by) -> Parameter | None:
    """One [parameters.NAME] table."""
    key = _key("parameters", pname)
    if not isinstance(ptab, dict):
        ch.err(key, f"expected a table (distribution = ..., ...), got {_fmt(ptab)}")
        return None
    dist = ptab.get("distribution", "grid" if "values" in ptab else None)
    if dist is None:
        ch.err(_key(key, "distribution"), f"missing: one of {', '.join(DISTRIBUTIONS)}")
        return None
    if ch.string(_key(key, "distribution"), dist, DISTRIBUTIONS) is None:
        return None
    allowed = {"distribution", "variables", "relative"} | {
        "grid": {"values"}, "uniform": {"low", "high"}, "log-uniform": {"low", "high"}, "normal": {"mean", "std", "low", "high"}
    }[dist]
    ch.unknown_keys(key, ptab, allowed)
    names = ptab.get("variables", [pname])
    if isinstance(names, str):
        names = [names]
    if not isinstance(names, list) or not names:
        ch.err(_key(key, "variables"), f"expected a list of variable names, got {_fmt(names)}")
        return None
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
    return p


def _explicit_cases(ch: _Checker, data: dict, fmus, parameters, set_by) -> list[dict]:
    """[[cases]]: table columns and a start table each."""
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
    return cases


def _connections(ch: _Checker, target_tab, fmus, start, set_by) -> list[tuple[str, str, str, str]]:
    """Target outputs -> servicer inputs: given, or every grasp.X -> target.X (as examples/mission.ssd)."""
    connections = []
    srv = fmus[SERVICER]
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
    return connections


def _metrics(ch: _Checker, data: dict, fmus, parameters, cases) -> list[Metric]:
    """[metrics.NAME]: signal, reduction, window and the crossing's options."""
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
    return metrics
