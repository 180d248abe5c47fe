#!/usr/bin/env python3
"""The import graph of the crate's layers, and the rules it must keep (docs/structure in README).

    python3 scripts/import_graph.py [--dot] [--src DIR]

A layer is a top-level module of src/ (a folder or a single file). Every `crate::X` path in a
layer's files (in `use` items, paths and doc links alike) is an edge to layer X. The rules:
  1. the physics never names the FMI layer: outside `fmu`, `fmi2` and `models`, no file names
     `crate::fmu`, `crate::fmi2` or `crate::models`;
  2. the layer graph has no cycle;
  3. no two modules (files) name each other.
Prints the edges and exits 1 with the broken rule when one is broken. Comments are ignored.
"""
import pathlib
import re
import sys

SRC = pathlib.Path(__file__).resolve().parent.parent / "src"
if "--src" in sys.argv:
    SRC = pathlib.Path(sys.argv[sys.argv.index("--src") + 1]).resolve()
FMI_SIDE = {"fmu", "fmi2", "models"}
PATH = re.compile(r"\bcrate::([a-z_0-9]+)(?:::([a-z_0-9]+))?(?:::([a-z_0-9]+))?")


def module_of(path: pathlib.Path) -> tuple[str, ...]:
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] in ("mod", "lib"):
        parts.pop()
    return tuple(parts)


def code_lines(text: str):
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("//"):
            continue
        yield line.split("//", 1)[0] if "\"" not in line else line


def main() -> int:
    files = sorted(SRC.rglob("*.rs"))
    modules = {module_of(f) for f in files}
    layer_edges: dict[str, set[str]] = {}
    module_edges: dict[tuple[str, ...], set[tuple[str, ...]]] = {}
    broken: list[str] = []
    for f in files:
        me = module_of(f)
        if not me:
            continue
        layer = me[0]
        for line in code_lines(f.read_text()):
            for m in PATH.finditer(line):
                names = [n for n in m.groups() if n]
                # The longest prefix that names a module of the crate is the edge's target.
                target = next((tuple(names[:k]) for k in range(len(names), 0, -1) if tuple(names[:k]) in modules), None)
                if target is None:
                    target = (names[0],)
                if target[0] != layer:
                    layer_edges.setdefault(layer, set()).add(target[0])
                    if layer not in FMI_SIDE and target[0] in FMI_SIDE:
                        broken.append(f"rule 1: {f.relative_to(SRC.parent)} names crate::{target[0]}")
                if target != me and not (me[: len(target)] == target):
                    module_edges.setdefault(me, set()).add(target)
    for a in sorted(layer_edges):
        print(f"{a} -> {', '.join(sorted(layer_edges[a]))}")
    # Rule 2: a cycle among layers (depth-first search).
    state: dict[str, int] = {}

    def visit(n: str, stack: list[str]) -> None:
        state[n] = 1
        for m in sorted(layer_edges.get(n, ())):
            if state.get(m) == 1:
                broken.append("rule 2: layer cycle " + " -> ".join(stack[stack.index(m):] + [m]))
            elif m not in state:
                visit(m, stack + [m])
        state[n] = 2

    for n in sorted(layer_edges):
        if n not in state:
            visit(n, [n])
    # Rule 3: two modules that name each other.
    for a, targets in module_edges.items():
        for b in targets:
            if a < b and a in module_edges.get(b, set()):
                broken.append(f"rule 3: {'::'.join(a)} and {'::'.join(b)} name each other")
    if "--dot" in sys.argv:
        print("digraph layers {")
        for a in sorted(layer_edges):
            for b in sorted(layer_edges[a]):
                print(f'  "{a}" -> "{b}";')
        print("}")
    sys.stdout.flush()
    for b in sorted(set(broken)):
        print(b, file=sys.stderr)
    sys.stderr.flush()
    print(f"{len(files)} files, {len(layer_edges)} layers with imports: "
          + ("no rule broken" if not broken else f"{len(broken)} broken"))
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
