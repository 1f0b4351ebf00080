"""Which of the package's source files a module depends on, transitively, read from the source.

Every ``import aisle...`` / ``from ..x import y`` inside the package counts, at any depth (imports
inside functions count: they run when the function does), and importing ``a.b.c`` counts the
packages ``a`` and ``a.b`` too (their ``__init__`` runs). The pipeline writes these files as each
stage's DVC deps (:mod:`aisle.experiments.pipeline`), :mod:`aisle.identity` hashes them into the
keys of expert files and runs, and ``tests/test_layers.py`` checks the layering with them, so a
hand-kept list cannot miss a file.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

__all__ = [
    "ROOT",
    "LAYERS",
    "layer_of",
    "layer_violations",
    "module_file",
    "package_imports",
    "source_imports",
    "source_text",
    "closure",
    "dependency_files",
    "all_modules",
]

#: The repository root (the directory holding the ``aisle`` package).
ROOT = Path(__file__).resolve().parents[1]
_PKG = "aisle"

#: The package's layers, bottom up: each layer's modules, and the layers it may import (its own
#: always). docs/architecture.md says what each holds; ``tests/test_layers.py`` checks every import.
LAYERS = {
    "config": ((f"{_PKG}", f"{_PKG}.numeric", f"{_PKG}.config"), ()),
    "identity": ((f"{_PKG}.sources", f"{_PKG}.identity", f"{_PKG}.files"), ("config",)),
    "model": ((f"{_PKG}.model",), ("config",)),
    "solvers": ((f"{_PKG}.solvers",), ("config",)),
    "slot": ((f"{_PKG}.slot",), ("config", "model", "solvers")),
    "learning": ((f"{_PKG}.learning",), ("config", "identity", "model", "solvers", "slot")),
    "planning": ((f"{_PKG}.planning",), ("config", "model", "solvers", "slot")),
    "schemes": (
        (f"{_PKG}.schemes", f"{_PKG}.results"),
        ("config", "identity", "model", "solvers", "slot", "learning", "planning"),
    ),
    "analysis": ((f"{_PKG}.analysis",), ("config", "model", "solvers", "slot")),
    "experiments": (
        (f"{_PKG}.experiments",),
        ("config", "identity", "model", "solvers", "slot", "learning", "planning", "schemes", "analysis"),
    ),
    "cli": (
        (f"{_PKG}.cli",),
        (
            "config",
            "identity",
            "model",
            "solvers",
            "slot",
            "learning",
            "planning",
            "schemes",
            "analysis",
            "experiments",
        ),
    ),
}


def layer_of(module: str) -> str:
    """The layer a module belongs to (the longest prefix in :data:`LAYERS`)."""
    best, length = None, -1
    for layer, (prefixes, _) in LAYERS.items():
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > length:
                best, length = layer, len(prefix)
    if best is None:
        raise KeyError(f"module {module!r} belongs to no layer of aisle.sources.LAYERS")
    return best


def layer_violations(root: Path = ROOT) -> list[tuple[str, str]]:
    """Every (module, imported module) pair in which a module imports from a layer it may not
    (a higher one, or a sibling); empty when the package keeps its layering."""
    out = []
    for module in all_modules(root):
        here = layer_of(module)
        allowed = set(LAYERS[here][1]) | {here}
        for imported in sorted(package_imports(module, Path(root))):
            if imported == _PKG:
                continue  # importing any submodule runs aisle/__init__ (config only)
            if layer_of(imported) not in allowed:
                out.append((module, imported))
    return out


def module_file(module: str, root: Path = ROOT) -> Path:
    """The source file of ``aisle.x.y`` (a module or a package's ``__init__.py``) under ``root``."""
    base = Path(root).joinpath(*module.split("."))
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    raise FileNotFoundError(f"no source for module {module!r}")


def _exists(module: str, root: Path) -> bool:
    try:
        module_file(module, root)
        return True
    except FileNotFoundError:
        return False


def all_modules(root: Path = ROOT) -> list[str]:
    """Every module of the package, by dotted name (packages by their own name), sorted."""
    root = Path(root)
    out = []
    for f in sorted((root / _PKG).rglob("*.py")):
        parts = f.relative_to(root).with_suffix("").parts
        out.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return out


def source_imports(tree: ast.AST, here: str, root: Path = ROOT) -> set:
    """The ``aisle`` modules a parsed source imports, with the packages on their paths. ``here`` is
    the package a relative import starts from (None for a script outside the package)."""
    found = set()
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            names = [target] + [f"{target}.{a.name}" for a in node.names]
        found.update(n for n in names if (n == _PKG or n.startswith(_PKG + ".")) and _exists(n, root))
    out = set()
    for name in found:  # importing a.b.c runs a/__init__ and a/b/__init__ too
        parts = name.split(".")
        out.update(p for p in (".".join(parts[:k]) for k in range(1, len(parts) + 1)) if _exists(p, root))
    return out


def source_text(path: Path) -> str:
    """A source file's text, read once per version of the file (keyed by its size and mtime)."""
    st = Path(path).stat()
    return _read(str(path), st.st_mtime_ns, st.st_size)


@cache
def _read(path: str, mtime_ns: int, size: int) -> str:
    return Path(path).read_text()


def package_imports(module: str, root: Path = ROOT) -> frozenset:
    """The ``aisle`` modules ``module`` imports directly (and the packages on their paths)."""
    st = module_file(module, root).stat()
    return _imports(module, Path(root), st.st_mtime_ns, st.st_size)


@cache
def _imports(module: str, root: Path, mtime_ns: int, size: int) -> frozenset:
    path = module_file(module, root)
    here = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    out = source_imports(ast.parse(source_text(path)), here, root)
    out.discard(module)
    return frozenset(out)


def closure(modules, root: Path = ROOT) -> set:
    """``modules`` and everything they import from the package, transitively."""
    todo, seen = list(modules), set()
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        todo.extend(package_imports(m, Path(root)) - seen)
    return seen


def dependency_files(modules, root: Path = ROOT) -> list[str]:
    """The source files (paths relative to ``root``, sorted) of :func:`closure`."""
    root = Path(root)
    return sorted(str(module_file(m, root).relative_to(root)) for m in closure(modules, root))
