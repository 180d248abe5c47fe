"""What the client knows of an FMU: its file, content hash and variables (from its
modelDescription.xml), and where the packaged FMUs are."""

from __future__ import annotations

import dataclasses
import hashlib
import os
import pathlib
import re
from typing import Any

from ffs.variables import fmi_major, scalars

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
    fmi: int = 2  # the FMI major version of its modelDescription.xml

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
        # FMI 2.0 names for both versions: element 2 of the FMI 3.0 array `q` is `q[2]` (ffs.variables)
        variables = {
            n: Variable(n, e.type, e.causality, e.variability, e.start, _opt_float(e.variable.min), _opt_float(e.variable.max),
                        e.variable.unit)
            for n, e in scalars(md).items()
        }
        de = md.defaultExperiment
        _INFO_CACHE[key] = FmuInfo(
            path, sha, md.modelName, variables,
            _opt_float(de.stopTime) if de else None, _opt_float(de.stepSize) if de else None, fmi_major(md),
        )
    return _INFO_CACHE[key]


def repo_root(start: pathlib.Path) -> pathlib.Path | None:
    for d in [start, *start.parents]:
        if (d / "Cargo.toml").is_file() and (d / "python" / "ffs_campaign").is_dir():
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
