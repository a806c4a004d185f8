"""The package's import layers (README, "Layout"): import-linter's contracts of pyproject.toml
hold, no module imports the package's root, and a function imports only optional heavy
dependencies (matplotlib, Dask) or what needs them."""

from __future__ import annotations

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "python" / "sphwave"

LAZY = ("matplotlib", "distributed", "dask", "imageio_ffmpeg", "tqdm", "importlib")
"""What a function may import: optional or heavy packages (tqdm.auto needs the optional
ipywidgets; importlib serves sphwave.plot's lazy import)."""

LAZY_MODULES = ("plot",)
"""The package's own modules a function may import: they import matplotlib."""


STUDY = {"validate.py", "report.py", "report_text.py", "report_figures.py"}
"""The validation study, which branch validation-bench moves to benches/validation (its imports
name the flat modules of before): delete this set when that branch is merged."""


def modules() -> list[Path]:
    return sorted(
        p
        for p in PACKAGE.rglob("*.py")
        if "__pycache__" not in p.parts and p.relative_to(PACKAGE).as_posix() not in STUDY
    )


def test_import_linter_contracts_hold():
    exe = shutil.which("lint-imports", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.fail("lint-imports is not installed: pip install '.[test]' installs it")
    out = subprocess.run(
        [exe, "--no-cache"],
        cwd=ROOT,
        env={"PYTHONPATH": str(ROOT / "python"), "PATH": str(Path(sys.executable).parent)},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    assert "0 broken" in out.stdout


def _package_of(path: Path, node: ast.ImportFrom) -> tuple[str, ...]:
    """The package (as path parts under PACKAGE) a relative ``from`` import names."""
    parts = path.relative_to(PACKAGE).with_suffix("").parts
    base = parts if path.name == "__init__.py" else parts[:-1]
    if path.name == "__init__.py":
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)] if node.level > 1 else base
    return (*base, *(node.module.split(".") if node.module else ()))


def test_no_module_imports_the_package_root():
    """``from .. import _core`` (a compiled module, which import-linter cannot see) reads as an
    import of the root package, which imports every layer: import the names needed instead."""
    found = []
    for path in modules():
        if path == PACKAGE / "__init__.py":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module == "sphwave":
                found.append(f"{path.relative_to(PACKAGE)}:{node.lineno}")
            if not (isinstance(node, ast.ImportFrom) and node.level and node.module is None):
                continue
            where = PACKAGE.joinpath(*_package_of(path, node))
            for alias in node.names:
                if not ((where / f"{alias.name}.py").exists() or (where / alias.name).is_dir()):
                    found.append(f"{path.relative_to(PACKAGE)}:{node.lineno} {alias.name}")
    assert not found, f"imports of a package's attribute, not of a module: {found}"


def test_functions_import_only_optional_heavy_dependencies():
    found = []
    for path in modules():
        for fn in ast.walk(ast.parse(path.read_text())):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.Import):
                    ok = all(a.name.split(".")[0] in LAZY for a in node.names)
                elif isinstance(node, ast.ImportFrom) and node.level == 0:
                    ok = (node.module or "").split(".")[0] in LAZY
                elif isinstance(node, ast.ImportFrom):
                    names = _package_of(path, node)[:1] or tuple(a.name for a in node.names)
                    ok = all(n in LAZY_MODULES for n in names)
                else:
                    continue
                if not ok:
                    found.append(f"{path.relative_to(PACKAGE)}:{node.lineno} {ast.unparse(node)}")
    assert not found, "imports inside functions other than optional heavy ones:\n" + "\n".join(
        found
    )
