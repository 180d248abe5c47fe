"""The test run's profile computes the shipped profile's bits (docs/verification.md): every output
of FreeFloatingServicer in three scenarios, its packaged release library against another build
of the same tree swapped into a copy of the FMU.

    cargo build --profile ci --lib && cargo run --release -p fmu-build
    .venv/bin/python scripts/profile_bits.py target/fmu/FreeFloatingServicer.fmu \
        target/ci/libfree_floating_servicer.so /tmp/ci.fmu

Exit code 1 if any output value differs in any bit."""
import pathlib
import sys
import zipfile

import numpy as np
from fmpy import simulate_fmu, read_model_description

src, so, out = (pathlib.Path(a) for a in sys.argv[1:4])
name = src.stem
swapped = 0
with zipfile.ZipFile(src) as zin, zipfile.ZipFile(out, "w") as zout:
    for i in zin.infolist():
        data = zin.read(i.filename)
        if i.filename == f"binaries/linux64/{name}.so":
            # Another build, or the comparison would be of a library with itself.
            assert data != so.read_bytes(), "the two libraries are the same file"
            data = so.read_bytes()
            swapped += 1
        zout.writestr(i, data)
assert swapped == 1, f"binaries/linux64/{name}.so is not in {src}"
md = read_model_description(str(src))
outs = [v.name for v in md.modelVariables if v.causality == "output"]
friction = {**{f"friction.coulomb[{i}]": 0.5 for i in range(1, 8)}, **{f"friction.viscous[{i}]": 0.2 for i in range(1, 8)}}
cases = {"default JT flexible": {}, "ID rigid": {"controller": 2, "flexibleJoints": False},
         "prescribed friction 1g": {"baseMode": 1, "gravity[3]": -9.81, **friction}}
worst = 0
for label, sv in cases.items():
    a = simulate_fmu(str(src), stop_time=3.0, output_interval=1e-3, output=outs, start_values=sv)
    b = simulate_fmu(str(out), stop_time=3.0, output_interval=1e-3, output=outs, start_values=sv)
    diff = sum(int(np.count_nonzero(a[k].tobytes() != b[k].tobytes())) if a[k].dtype != np.float64
               else int(np.count_nonzero(a[k].view(np.uint64) != b[k].view(np.uint64))) for k in outs)
    print(f"{label}: {len(outs)} outputs x {len(a)} rows, differing bits in {diff} values")
    worst = max(worst, diff)
sys.exit(1 if worst else 0)
