"""Measure the Python package's structure: ``python benches/structure.py [python/sphwave]``.

Prints the number of modules, the import arrows between them (module-level and inside functions,
each counted once per pair), the longest chain of module-level imports, the import cycles, the
imports made inside functions (other than of optional heavy dependencies), the lines and the
largest files. Static (``ast``): nothing is imported.
"""

from __future__ import annotations

import ast
import sys
from collections import defaultdict
from pathlib import Path

OPTIONAL = ("matplotlib", "distributed", "dask", "imageio_ffmpeg", "meshio", "tqdm")
"""Third-party packages a function may import on first use (optional or heavy)."""


def module_name(root: Path, path: Path) -> str:
    parts = [root.name, *path.relative_to(root).with_suffix("").parts]
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def resolve(current: str, is_pkg: bool, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = current.split(".")
    if not is_pkg:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join([*base, node.module] if node.module else base)


def targets(current: str, is_pkg: bool, node: ast.AST, modules: set[str]) -> list[str]:
    """The package's modules an import statement imports."""
    out = []
    if isinstance(node, ast.Import):
        for alias in node.names:
            name = alias.name
            while name and name not in modules:
                name = name.rpartition(".")[0]
            if name:
                out.append(name)
    elif isinstance(node, ast.ImportFrom):
        base = resolve(current, is_pkg, node)
        for alias in node.names:
            sub = f"{base}.{alias.name}"
            if sub in modules:
                out.append(sub)
            else:
                name = base
                while name and name not in modules:
                    name = name.rpartition(".")[0]
                if name:
                    out.append(name)
    return out


def inside_functions(tree: ast.Module) -> list[ast.AST]:
    found = []
    for fn in ast.walk(tree):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for node in ast.walk(fn):
                if isinstance(node, (ast.Import, ast.ImportFrom)):
                    found.append(node)
    return found


def type_checking_imports(tree: ast.Module) -> set[ast.AST]:
    out: set[ast.AST] = set()
    for node in tree.body:
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            out.update(n for n in ast.walk(node) if isinstance(n, (ast.Import, ast.ImportFrom)))
    return out


def main(argv: list[str]) -> int:
    root = Path(argv[0] if argv else "python/sphwave").resolve()
    files = sorted(p for p in root.rglob("*.py") if "__pycache__" not in p.parts)
    modules = {module_name(root, p): p for p in files}
    names = set(modules)
    compiled = {module_name(root, p) for p in root.rglob("*.pyi")} - names  # e.g. _core
    arrows: set[tuple[str, str]] = set()
    top: dict[str, set[str]] = defaultdict(set)
    local: list[str] = []
    for name, path in modules.items():
        tree = ast.parse(path.read_text())
        is_pkg = path.name == "__init__.py"
        nested = set(inside_functions(tree))
        typing_only = type_checking_imports(tree)
        for node in ast.walk(tree):
            if not isinstance(node, (ast.Import, ast.ImportFrom)) or node in typing_only:
                continue
            for t in targets(name, is_pkg, node, names | compiled):
                if t in compiled:
                    continue
                if t != name:
                    arrows.add((name, t))
                    if node not in nested:
                        top[name].add(t)
            if node in nested:
                first = (
                    node.names[0].name
                    if isinstance(node, ast.Import)
                    else resolve(name, is_pkg, node)
                )
                if first.split(".")[0] not in OPTIONAL:
                    local.append(f"{path.relative_to(root)}:{node.lineno} {ast.unparse(node)}")
    # cycles: strongly connected components of all arrows (Tarjan)
    graph: dict[str, set[str]] = defaultdict(set)
    for a, b in arrows:
        graph[a].add(b)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    sccs: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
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
            if len(comp) > 1:
                sccs.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(names):
        if v not in index:
            visit(v)
    # longest chain of module-level imports, over the graph with each cycle taken as one node
    comp_of = {v: i for i, comp in enumerate(sccs) for v in comp}
    node = {v: comp_of.get(v, v) for v in names}
    dag: dict[object, set[object]] = defaultdict(set)
    for a, bs in top.items():
        for b in bs:
            if node[a] != node[b]:
                dag[node[a]].add(node[b])
    depth: dict[object, int] = {}

    def longest(v: object) -> int:
        if v not in depth:
            depth[v] = max((1 + longest(w) for w in dag[v]), default=0)
        return depth[v]

    chain = max((longest(node[v]) for v in names), default=0)
    lines = {p: len(p.read_text().splitlines()) for p in files}
    print(f"package {root}")
    print(f"modules: {len(files)} ({sum(1 for p in files if p.name == '__init__.py')} __init__)")
    print(f"import arrows between modules: {len(arrows)}")
    print(f"longest chain of module-level imports: {chain} arrows")
    print(f"import cycles: {len(sccs)}")
    for comp in sccs:
        print(f"  {' <-> '.join(comp)}")
    print(f"imports inside functions (package modules or non-optional packages): {len(local)}")
    for text in local:
        print(f"  {text}")
    print(f"lines: {sum(lines.values())}")
    print("largest files:")
    for p, n in sorted(lines.items(), key=lambda kv: -kv[1])[:6]:
        print(f"  {n:5d} {p.relative_to(root)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
