#!/usr/bin/env python3
"""Checks the #include lines of every module against the module graph in cmake/module_graph.txt.

A file in src/<module>/ or include/rotorsim/<module>/ may include its own module's headers, core's and
those of the modules on its line of the graph (direct, not transitive). Physics modules must not include
the headers that read files, clocks or messages (the physics is pure: the boundary is config/ and exec/).
Prints one line per violation (file:line: what was included, what is allowed) and exits 1 if any.

Usage: tools/check_layers.py [--root DIR] [--graph FILE]
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
# Headers with no module of their own (generated at configure time), allowed everywhere.
ANY_MODULE = {"rotorsim/version.hpp"}
# The modules that are physics: no file, clock, console or message I/O in them.
PHYSICS = {"blade", "aero", "inflow", "panel", "rotor", "fuselage", "aircraft", "analysis"}
IO_HEADERS = ("fstream", "filesystem", "chrono", "iostream", "cstdio", "yaml-cpp/", "assimp/", "lcm/",
              "spdlog/", "CLI/")


def read_graph(path):
    graph = {}
    for n, raw in enumerate(path.read_text().splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        m = re.fullmatch(r"([a-z_]+):\s*(.*)", line)
        if not m:
            sys.exit(f"{path}:{n}: expected 'module: dependencies', got {raw!r}")
        module, deps = m.group(1), m.group(2).split()
        for d in deps:
            if d not in graph:
                sys.exit(f"{path}:{n}: module '{module}' uses '{d}', which is not defined on a line above it")
        graph[module] = set(deps)
    return graph


def module_files(root, module):
    for base in (root / "src" / module, root / "include" / "rotorsim" / module):
        if base.is_dir():
            yield from sorted(p for p in base.rglob("*") if p.suffix in (".cpp", ".hpp", ".h", ".cc"))


def check(root, graph):
    problems = []
    for top in (root / "src", root / "include" / "rotorsim"):
        if not top.is_dir():
            continue
        for d in sorted(p for p in top.iterdir() if p.is_dir()):
            if d.name not in graph:
                problems.append(f"{d.relative_to(root)}: module '{d.name}' is not in the module graph")
    for module, deps in graph.items():
        allowed = {module, "core"} | deps
        for f in module_files(root, module):
            for n, text in enumerate(f.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(text)
                if not m:
                    continue
                inc = m.group(1)
                where = f"{f.relative_to(root)}:{n}"
                if inc.startswith("../") or "/src/" in inc or inc.startswith("src/"):
                    problems.append(f"{where}: includes {inc!r} by a relative path into another directory")
                    continue
                if inc.startswith("rotorsim/") and inc not in ANY_MODULE:
                    parts = inc.split("/")
                    target = parts[1] if len(parts) > 2 else None
                    if target not in allowed:
                        problems.append(f"{where}: module '{module}' includes {inc!r}; it may include only "
                                        f"{', '.join(sorted(allowed))} (cmake/module_graph.txt)")
                elif module in PHYSICS and any(inc == h or inc.startswith(h) for h in IO_HEADERS):
                    problems.append(f"{where}: physics module '{module}' includes <{inc}> (file, clock, console "
                                    f"or message I/O belongs in config/ or exec/)")
    return problems


def main():
    here = pathlib.Path(__file__).resolve().parent.parent
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", type=pathlib.Path, default=here, help="source tree (default: this checkout)")
    ap.add_argument("--graph", type=pathlib.Path, help="module graph (default: ROOT/cmake/module_graph.txt)")
    a = ap.parse_args()
    graph = read_graph(a.graph or a.root / "cmake" / "module_graph.txt")
    problems = check(a.root, graph)
    n_files = sum(1 for m in graph for _ in module_files(a.root, m))
    for p in problems:
        print(p)
    print(f"check_layers: {n_files} files of {len(graph)} modules checked against the graph, "
          f"{len(problems)} violation(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
