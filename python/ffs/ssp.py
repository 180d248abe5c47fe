"""SSP 1.0 systems: read an .ssd (components, parameter bindings, connections) and pack it with
its FMUs into an .ssp archive that libcosim loads (`ffs.libcosim.run`)."""

from __future__ import annotations

import pathlib
import xml.etree.ElementTree as ET
import zipfile

from .fmus import fmu_path

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
_KINDS = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true", "String": str}


def read_ssd(path):
    """Components {name: (source, {param: value})} and connections [(elem, conn, elem, conn)]."""
    root = ET.parse(path).getroot()
    comps = {}
    for c in root.iter(f"{{{NS['ssd']}}}Component"):
        params = {}
        for p in c.iter(f"{{{NS['ssv']}}}Parameter"):
            (v,) = list(p)
            params[p.get("name")] = _KINDS[v.tag.split("}")[1]](v.get("value"))
        comps[c.get("name")] = (c.get("source"), params)
    conns = [
        (k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
        for k in root.iter(f"{{{NS['ssd']}}}Connection")
    ]
    return comps, conns


def component_fmu(source: str, fmu_dir=None) -> pathlib.Path:
    """The packaged FMU a component's `source` (resources/NAME.fmu) names."""
    return fmu_path(pathlib.Path(source).stem, fmu_dir)


def pack(ssd, out_dir, fmu_dir=None) -> pathlib.Path:
    """OUT_DIR/<ssd stem>.ssp = SystemStructure.ssd + resources/<the FMUs the SSD names>."""
    ssd = pathlib.Path(ssd)
    comps, _ = read_ssd(ssd)
    path = pathlib.Path(out_dir) / f"{ssd.stem}.ssp"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(ssd, "SystemStructure.ssd")
        for source, _ in comps.values():
            z.write(component_fmu(source, fmu_dir), source)
    return path


class System:
    """An SSD's components as unzipped FMUs, with its parameter set and connections, run by the
    fixed-step master of `ffs.cosim` (the FMUs are unzipped once, for every run)."""

    def __init__(self, ssd, fmu_dir=None):
        from .cosim import Fmu

        self.ssd = pathlib.Path(ssd)
        comps, self.connections = read_ssd(self.ssd)
        self.params = {name: params for name, (_, params) in comps.items()}
        self.fmus = {name: Fmu.extract(component_fmu(src, fmu_dir)) for name, (src, _) in comps.items()}

    def run(self, stop: float, step: float, record: dict, overrides=None, events=()):
        """(times, {component: array of `record[component]`}); `overrides` {component: {parameter:
        value}} go on top of the SSD's parameter set; `events` [(time, component, input, value)]
        (`ffs.cosim.simulate`). Raises ffs.cosim.CosimError."""
        from .cosim import simulate

        overrides = overrides or {}
        start = {name: {**p, **overrides.get(name, {})} for name, p in self.params.items()}
        return simulate(self.fmus, stop, step, start=start, connections=self.connections, record=record, echo=True,
                        events=events)

    def close(self):
        for f in self.fmus.values():
            f.close()
