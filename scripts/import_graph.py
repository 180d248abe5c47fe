#!/usr/bin/env python3
"""The import graph of the crate's layers, and the rules it must keep (docs/structure in README).

    python3 scripts/import_graph.py [--dot] [--src DIR]

A layer is a top-level module of src/ (a folder or a single file). Every `crate::X` path in a
layer's files (in `use` items, paths and doc links alike) is an edge to layer X. The rules:
  1. the physics never names the FMI layer: outside `fmu`, `fmi2`, `fmi3` and `models`, no file names
     `crate::fmu`, `crate::fmi2`, `crate::fmi3` or `crate::models`;
  2. the layer graph has no cycle, of any length;
  3. the module (file) graph has no cycle, of any length: no two modules name each other, nor
     three or more in a ring.
Prints the edges and exits 1 with the broken rule when one is broken, naming for rules 2 and 3 a
shortest cycle of each strongly connected group (and the group's members when it has more).
Comments are ignored.
"""
import pathlib
import re
import sys
from collections import deque

SRC = pathlib.Path(__file__).resolve().parent.parent / "src"
if "--src" in sys.argv:
    SRC = pathlib.Path(sys.argv[sys.argv.index("--src") + 1]).resolve()
FMI_SIDE = {"fmu", "fmi2", "fmi3", "models"}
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


def strongly_connected(edges: dict) -> list[list]:
    """The strongly connected components of more than one node of the graph `edges` (node ->
    set of nodes), each sorted, in sorted order (Tarjan's algorithm, iterative)."""
    nodes = sorted(set(edges) | {m for ts in edges.values() for m in ts})
    index: dict = {}
    low: dict = {}
    on_stack: set = set()
    stack: list = []
    groups: list[list] = []
    for root in nodes:
        if root in index:
            continue
        work = [(root, iter(sorted(edges.get(root, ()))))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            n, it = work[-1]
            m = next(it, None)
            if m is not None:
                if m not in index:
                    index[m] = low[m] = len(index)
                    stack.append(m)
                    on_stack.add(m)
                    work.append((m, iter(sorted(edges.get(m, ())))))
                elif m in on_stack:
                    low[n] = min(low[n], index[m])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[n])
            if low[n] == index[n]:
                group = []
                while True:
                    x = stack.pop()
                    on_stack.discard(x)
                    group.append(x)
                    if x == n:
                        break
                if len(group) > 1:
                    groups.append(sorted(group))
    return sorted(groups)


def shortest_cycle(edges: dict, group: list) -> list:
    """A shortest cycle inside the strongly connected `group`, as the path [a, ..., a] (a
    breadth-first search from each member; of equally short ones, the one from the first)."""
    members, best = set(group), None
    for start in group:
        parent = {start: None}
        queue = deque([start])
        while queue:
            n = queue.popleft()
            if start in edges.get(n, ()):  # n closes the cycle: the first such n is the nearest
                path = [n]
                while parent[path[-1]] is not None:
                    path.append(parent[path[-1]])
                cycle = path[::-1] + [start]
                if best is None or len(cycle) < len(best):
                    best = cycle
                break
            for m in sorted(edges.get(n, ())):
                if m in members and m not in parent:
                    parent[m] = n
                    queue.append(m)
    assert best is not None, "a strongly connected group has a cycle"
    return best


def cycles(rule: str, kind: str, edges: dict, name=str) -> list[str]:
    """One line per strongly connected group of `edges`: a shortest cycle, and the members."""
    out = []
    for group in strongly_connected(edges):
        cycle = " -> ".join(name(n) for n in shortest_cycle(edges, group))
        more = f" (strongly connected: {', '.join(name(n) for n in group)})" if len(group) > 2 else ""
        out.append(f"{rule}: {kind} cycle {cycle}{more}")
    return out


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
    # Rule 2: a cycle among layers, rule 3: among modules (files), of any length.
    broken += cycles("rule 2", "layer", layer_edges)
    broken += cycles("rule 3", "module", module_edges, name="::".join)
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
