"""A validated campaign and its cases: case i is draw r = i // (grid points × explicit cases) of
the random parameters, combined with one grid point and one explicit case (see the package's
docstring); `case_spec(i)` is everything a worker needs for it, as plain data."""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
from typing import Any

from .common import SERVICER
from .distributions import Parameter
from .expressions import eval_expression
from .fmu import FmuInfo, Variable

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
