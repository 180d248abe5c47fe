"""The settling of every loop of built servicer FMUs (docs/arms.md, "The closed-loop check"):
each FMU with its defaults and the built-in manoeuvre (1 s to 9 s) for 30 s, JT and ID on rigid
and flexible joints, the URDF's friction off (and on with --friction), and the worst pose error
after 12 s and over 20–30 s. Writes a Markdown table to stdout and, with --out, a CSV.

    .venv/bin/python examples/arm_loops.py target/fmu/Ur10Servicer.fmu target/fmu/Xarm7Servicer.fmu
"""

import argparse
import csv
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "python"))

from ffs.arms import LOOPS, settling  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmus", nargs="+", type=pathlib.Path)
    ap.add_argument("--friction", action="store_true", help="the URDF's friction on")
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--out", type=pathlib.Path, help="a CSV of every run")
    a = ap.parse_args(argv)
    rows = []
    print("| arm | " + " | ".join(label for label, _, _ in LOOPS) + " |")
    print("|---|" + "---|" * len(LOOPS))
    for fmu in a.fmus:
        cells = []
        for label, controller, flexible in LOOPS:
            m = settling(fmu, controller, flexible, friction=a.friction, stop=a.stop)
            rows.append({"fmu": fmu.stem, "loop": label, **m})
            cells.append(f"{m['after_12_mm']:.3f} mm / {m['after_12_deg']:.3f}°; {m['late_mm']:.4f} / {m['late_deg']:.4f}")
        print(f"| {fmu.stem} | " + " | ".join(cells) + " |", flush=True)
    if a.out:
        with open(a.out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
