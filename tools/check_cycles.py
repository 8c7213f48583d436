#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""No call cycles between the files of one layer.

Reads the object files of a library or program with nm: file A calls file B when A
leaves undefined a symbol that B defines. The layer is cycle-free when no file's
functions are called back, directly or through others, by a file it calls, i.e. when
every strongly connected component of that graph is a single file.

Usage: check_cycles.py LABEL OBJECT...   (exit 0: no cycle; 1: cycles, listed)
"""
import os
import subprocess
import sys


def symbols(obj):
    out = subprocess.run(["nm", "-P", obj], check=True, capture_output=True, text=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) < 2:
            continue
        name, kind = parts[0], parts[1]
        if kind == "U":
            undefined.add(name)
        elif kind in "TDBRCVWG":
            defined.add(name)
    return defined, undefined


def name_of(obj):
    base = os.path.basename(obj)
    return base[:-2] if base.endswith(".o") else base


def components(nodes, edges):
    """Tarjan's strongly connected components."""
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(sorted(comp))

    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return out


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    label, objs = argv[1], argv[2:]
    owner, needs = {}, {}
    for obj in objs:
        defined, undefined = symbols(obj)
        f = name_of(obj)
        needs[f] = undefined
        for s in defined:
            owner[s] = f
    edges = {f: set() for f in needs}
    via = {}
    for f, undefined in needs.items():
        for s in undefined:
            g = owner.get(s)
            if g and g != f:
                edges[f].add(g)
                via.setdefault((f, g), s)
    cycles = [c for c in components(needs, edges) if len(c) > 1]
    if not cycles:
        print(f"check_cycles: {label}: {len(needs)} files, {sum(map(len, edges.values()))} calls "
              "between them, no cycle")
        return 0
    for c in cycles:
        print(f"check_cycles: {label}: cycle among {', '.join(c)}:")
        for f in c:
            for g in sorted(edges[f] & set(c)):
                print(f"  {f} -> {g} ({via[(f, g)]})")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
