"""The comparison of two recordings: modelDescriptions, output bits, serialized states, the
excuses of FIXED, and the report (docs/bit_identity.md, *What is compared*)."""

from __future__ import annotations

import struct
import zipfile
import xml.etree.ElementTree as ET

import numpy as np

from .scenarios import MODELS, SCENARIOS

# Differences that a fix made on purpose, against a base built before it: (scenario, row phase,
# step index, output-name prefix, why). Only those values are excused, each is reported, and
# --strict excuses none. A base built after the fix simply shows none of them.
FIXED = [
    # Setting the same inputs again at a pending control instant on a prescribed base made the
    # mount wrench combine the derivative kept by the plant with the workspace's kinematics of
    # the sampled base (that of the inputs) instead of the integrated one: 4e-5 relative, in
    # the read after fmi2SetReal at t = 0 only. Now the read gives the exitInitializationMode
    # values, as a fresh instance does.
    ("servicer_prescribed_base_friction_1g_1ms", "run:inputs", 0, "baseWrench.",
     "the mount wrench no longer reads the kinematics of the sampled base (explicit data flow)"),
    ("servicer_prescribed_base_friction_1g_rigid_id_1ms", "run:inputs", 0, "baseWrench.",
     "the mount wrench no longer reads the kinematics of the sampled base (explicit data flow)"),
]


def model_description_signature(fmu):
    """What both builds must declare alike: GUID, the co-simulation attributes and every
    variable's name, value reference, type, causality, variability, initial, start and the
    outputs' dependencies. Also returns the raw XML bytes (reported, not required equal)."""
    with zipfile.ZipFile(fmu) as z:
        raw = z.read("modelDescription.xml")
    root = ET.fromstring(raw)
    sig = {"guid": root.get("guid"), "fmiVersion": root.get("fmiVersion"), "modelName": root.get("modelName")}
    cs = root.find("CoSimulation")
    sig["CoSimulation"] = tuple(sorted(cs.attrib.items())) if cs is not None else None
    variables = []
    for sv in root.iter("ScalarVariable"):
        typ = next(iter(sv))
        variables.append((sv.get("name"), sv.get("valueReference"), typ.tag, sv.get("causality"),
                          sv.get("variability"), sv.get("initial"), typ.get("start"), typ.get("unit"),
                          typ.get("min"), typ.get("max")))
    sig["variables"] = variables
    ms = root.find("ModelStructure")
    sig["outputs"] = [(u.get("index"), u.get("dependencies"), u.get("dependenciesKind"))
                      for u in (ms.find("Outputs") if ms is not None and ms.find("Outputs") is not None else [])]
    return sig, raw


def outputs_of(md_sig):
    """[(name, vr, type)] of every output, in declaration order."""
    return [(n, int(vr), t) for (n, vr, t, c, *_rest) in md_sig["variables"] if c == "output"]


def excuse_fixed(name, diff, labels, order, strict):
    """Clears from `diff` the values that FIXED excuses for scenario `name`; returns the notes."""
    notes = []
    if strict:
        return notes
    for scenario, phase, step, prefix, why in FIXED:
        if scenario != name:
            continue
        rows = [r for r, lab in enumerate(labels) if lab[0] == phase and lab[1] == step]
        cols = [c for c, n in enumerate(order) if n.startswith(prefix)]
        sub = np.ix_(rows, cols)
        n = int(diff[sub].sum())
        diff[sub] = False
        notes.append(f"excused {n} differing values of {prefix}* at {phase} {step}: {why}")
    return notes


def as_float(bits: np.ndarray) -> np.ndarray:
    return bits.astype(np.uint64).view(np.float64)


def compare_bits(ra: np.ndarray, rb: np.ndarray, typ):
    """Two recordings (rows x outputs, uint64 bit patterns; typ: each column's FMI type) ->
    (mask of differing values, their number, max |difference|: float difference for Reals, nan
    if a NaN is involved; 0.0 with differing bits means signed zeros)."""
    diff = ra != rb
    ndiff = int(diff.sum())
    maxd = 0.0
    if ndiff:
        real_cols = np.array([t == "Real" for t in typ])
        with np.errstate(invalid="ignore", over="ignore"):
            da = np.where(real_cols[None, :], np.abs(as_float(ra) - as_float(rb)),
                          np.abs(ra.view(np.int64) - rb.view(np.int64)).astype(float))
        da = da[diff]
        maxd = float("nan") if np.isnan(da).any() else float(da.max())
    return diff, ndiff, maxd


def relative_to_range(ra, rb, diff, typ, order):
    """The largest |difference| of a Real output relative to the range (max - min) that output
    spans in the base's recording: (that ratio, the output's name), or (nan, None)."""
    best, worst = float("nan"), None
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        for c in np.nonzero(diff.any(axis=0))[0]:
            if typ[c] != "Real":
                continue
            a, b = as_float(ra[:, c]), as_float(rb[:, c])
            fin = a[np.isfinite(a)]
            span = float(fin.max() - fin.min()) if fin.size else float("nan")
            rel = float(np.abs(a - b)[diff[:, c]].max()) / span if span > 0 else float("nan")
            if worst is None or rel > best:
                best, worst = rel, order[c]
    return best, worst


def differing_rows(diff, labels):
    """'A of B rows (phase: a of b, ...)': the rows (communication points) with a difference."""
    bad = diff.any(axis=1)
    phases = {}
    for r, lab in enumerate(labels):
        p = phases.setdefault(lab[0], [0, 0])
        p[0] += int(bad[r])
        p[1] += 1
    return (f"{int(bad.sum())} of {len(labels)} rows ("
            + ", ".join(f"{ph} {a} of {b}" for ph, (a, b) in phases.items() if a) + ")")


def hexval(bits: int, typ: str) -> str:
    if typ == "Real":
        f = struct.unpack("<d", struct.pack("<Q", int(bits)))[0]
        return f"0x{int(bits):016x} ({f.hex()} = {f!r})"
    return f"0x{int(bits):016x} ({np.uint64(bits).view(np.int64)})"


def compare_model_descriptions(base_dir, cur_dir):
    """Prints one line per model; returns the differences found (an FMU missing in the base is one)."""
    problems = []
    for m in MODELS:
        if not (base_dir / f"{m}.fmu").is_file():
            problems.append(f"{m}: no {m}.fmu in the base (its scenarios are not run)")
            print(f"modelDescription {m:22s} missing in the base")
            continue
        a, araw = model_description_signature(base_dir / f"{m}.fmu")
        b, braw = model_description_signature(cur_dir / f"{m}.fmu")
        for key in a:
            if a[key] != b[key]:
                if key == "variables":
                    da = {x[0]: x for x in a[key]}
                    db = {x[0]: x for x in b[key]}
                    if list(da) != list(db):
                        problems.append(f"{m}: variable lists differ (base {len(da)}, current {len(db)}; "
                                        f"only in base {sorted(set(da) - set(db))[:5]}, only in current "
                                        f"{sorted(set(db) - set(da))[:5]}, or their order)")
                    for n in da:
                        if n in db and da[n] != db[n]:
                            problems.append(f"{m}: variable {n}: base {da[n][1:]} current {db[n][1:]}")
                            break
                elif key == "outputs":  # the <ModelStructure> outputs: which differ, not all of them
                    changed = [i for i, (x, y) in enumerate(zip(a[key], b[key])) if x != y]
                    problems.append(f"{m}: ModelStructure outputs: base {len(a[key])}, current {len(b[key])}"
                                    + (f", the first that differs: base {a[key][changed[0]]!r:.300} current "
                                       f"{b[key][changed[0]]!r:.300}" if changed else ""))
                else:
                    problems.append(f"{m}: {key}: base {a[key]!r} current {b[key]!r}")
        n_out = len(outputs_of(a))
        same_xml = araw == braw
        print(f"modelDescription {m:22s} guid {a['guid']} variables {len(a['variables'])} outputs {n_out} "
              f"{'same' if not [p for p in problems if p.startswith(m + ':')] else 'DIFFERENT'}"
              f" (xml bytes {'identical' if same_xml else 'differ'})")
    return problems


def output_types(cur_dir):
    """{model: {output name: FMI type}} of the build under test, the facility's prefixed."""
    types = {}
    for m in MODELS:
        sig, _ = model_description_signature(cur_dir / f"{m}.fmu")
        types[m] = {n: t for (n, _vr, t) in outputs_of(sig)}
    types["facility"] = {**{f"servicer.{n}": t for n, t in types["FreeFloatingServicer"].items()},
                         **{f"emulator.{n}": t for n, t in types["BaseEmulator"].items()}}
    return types


def report(base, cur, types, args):
    """Prints one line per scenario (and the details of a failing one); returns (failed, values
    compared, values excused by FIXED)."""
    print(f"{'scenario':50s} {'steps':>6s} {'outputs':>7s} {'values':>9s} {'max|diff|':>10s} {'differing':>9s}"
          f" {'state':>6s} {'s base':>6s} {'s cur':>6s}")
    failed, total_values, total_excused = False, 0, 0
    for sc in SCENARIOS:
        if sc.name not in base:
            continue
        a, b = base[sc.name], cur[sc.name]
        if a["unavailable"] or b["unavailable"]:
            why = "; ".join(f"{side}: {r['unavailable']}" for side, r in (("base", a), ("current", b)) if r["unavailable"])
            counted = bool(b["unavailable"]) or not args.common
            print(f"{sc.name:50s} {len(sc.steps):6d} {'-':>7s} {'-':>9s} {'-':>10s} {'SKIPPED':>9s}")
            print(f"  {why}" + ("" if counted else " (not counted: --common)"))
            failed |= counted
            continue
        if a["error"] or b["error"]:
            print(f"{sc.name:50s} {len(sc.steps):6d} {'-':>7s} {'-':>9s} {'-':>10s} {'FAILED':>9s}")
            for side, r in (("base", a), ("current", b)):
                if r["error"]:
                    print(f"  {side} failed: {r['error']}")
            failed = True
            continue
        ra, la, oa, ea = a["rows"], a["labels"], a["order"], a["extra"]
        rb, lb, ob, eb = b["rows"], b["labels"], b["order"], b["extra"]
        nsteps = sum(1 for lab in la if lab[0].endswith(":step"))  # fmi2DoStep calls
        if oa != ob or ra.shape != rb.shape or la != lb:
            print(f"{sc.name:50s} {len(sc.steps):6d} {len(ob):7d} {'-':>9s} {'-':>10s} {'SHAPE':>9s}")
            print(f"  the recorded outputs differ in shape: base {ra.shape} current {rb.shape}")
            failed = True
            continue
        typ = [types[sc.model][n] for n in ob]
        diff, ndiff, maxd = compare_bits(ra, rb, typ)
        notes = excuse_fixed(sc.name, diff, la, ob, args.strict)
        total_excused += ndiff - int(diff.sum())
        if notes:
            ndiff = int(diff.sum())
            maxd = compare_bits(np.where(diff, ra, 0), np.where(diff, rb, 0), typ)[2]
        state_col = "-"
        sa, sb = ea.get("serialized_state"), eb.get("serialized_state")
        if sa is not None or sb is not None:
            same_blob = sa is not None and sb is not None and sa.shape == sb.shape and np.array_equal(sa, sb)
            state_col = "same" if same_blob else "DIFF"
            if not same_blob:
                nb = int((sa != sb).sum()) if sa is not None and sb is not None and sa.shape == sb.shape else -1
                notes.append(f"serialized FMU states differ: {len(sa) if sa is not None else None} vs "
                             f"{len(sb) if sb is not None else None} bytes"
                             + (f", {nb} bytes differ, the first at offset {int(np.argmax(sa != sb))}" if nb > 0 else ""))
            for side, e in (("base", ea), ("current", eb)):
                if not e.get("state_reproduces", True):
                    notes.append(f"{side}: the run from the restored / deserialized state does not reproduce the first run")
            if not eb.get("state_reproduces", True) or (not same_blob and not args.common):
                failed = True
        total_values += diff.size
        print(f"{sc.name:50s} {nsteps:6d} {len(ob):7d} {diff.size:9d} {maxd:10.3g} {ndiff:9d} {state_col:>6s}"
              f" {a['seconds']:6.1f} {b['seconds']:6.1f}")
        for n in notes:
            print(f"  {n}")
        if ndiff:
            failed = True
            rows_, cols_ = np.nonzero(diff)
            for r, c in list(zip(rows_, cols_))[: args.diffs]:
                phase, k, t = la[r]
                print(f"  first difference: {ob[c]} at step {k} ({phase}, t = {t!r}): "
                      f"base {hexval(ra[r, c], typ[c])} current {hexval(rb[r, c], typ[c])}")
            bad = sorted({ob[c] for c in cols_})
            print(f"  differing outputs ({len(bad)}): {', '.join(bad[:12])}{' ...' if len(bad) > 12 else ''}")
            rel, worst = relative_to_range(ra, rb, diff, typ, ob)
            print(f"  differing at {differing_rows(diff, la)}; largest difference relative to the output's range: "
                  f"{rel:.3g} ({worst})")
    return failed, total_values, total_excused
