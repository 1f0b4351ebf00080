"""Which of the package's source files a module depends on, transitively.

Read from the source (``ast``): every ``import aisle...`` / ``from ..x import y`` inside the package,
at any depth (imports inside functions count: they run when the function does). The pipeline
writes these files as each stage's DVC deps (:mod:`aisle.experiments.pipeline`), the expert files and the run store
hashes them into its keys, so a change in any module a result depends on recomputes it, and a
hand-kept list cannot miss a file.
"""

from __future__ import annotations

import ast
import hashlib
from functools import lru_cache
from pathlib import Path

__all__ = ["ROOT", "module_file", "package_imports", "closure", "dependency_files", "code_version"]

#: The repository root (the directory holding the ``aisle`` package).
ROOT = Path(__file__).resolve().parents[1]
_PKG = "aisle"


def module_file(module: str) -> Path:
    """The source file of ``aisle.x.y`` (a module or a package's ``__init__.py``)."""
    parts = module.split(".")
    base = ROOT.joinpath(*parts)
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    raise FileNotFoundError(f"no source for module {module!r}")


def _is_package(module: str) -> bool:
    return module_file(module).name == "__init__.py"


def _exists(module: str) -> bool:
    try:
        module_file(module)
        return True
    except FileNotFoundError:
        return False


@lru_cache(maxsize=None)
def package_imports(module: str) -> frozenset:
    """The ``aisle`` modules ``module`` imports directly (and the packages on their paths)."""
    tree = ast.parse(module_file(module).read_text())
    here = module if _is_package(module) else module.rsplit(".", 1)[0]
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
        for name in names:
            if name == _PKG or name.startswith(_PKG + "."):
                if _exists(name):
                    found.add(name)
    out = set()
    for name in found:                          # importing a.b.c runs a/__init__ and a/b/__init__ too
        parts = name.split(".")
        for k in range(1, len(parts) + 1):
            prefix = ".".join(parts[:k])
            if _exists(prefix):
                out.add(prefix)
    out.discard(module)
    return frozenset(out)


def closure(modules) -> set:
    """``modules`` and everything they import from the package, transitively."""
    todo, seen = list(modules), set()
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        todo.extend(package_imports(m) - seen)
    return seen


def dependency_files(modules) -> list[str]:
    """The source files (paths relative to the repository root, sorted) of :func:`closure`."""
    return sorted(str(module_file(m).relative_to(ROOT)) for m in closure(modules))


def code_version(modules) -> str:
    """A hash of the source of :func:`dependency_files` (16 hex digits)."""
    h = hashlib.sha256()
    for rel in dependency_files(modules):
        h.update(rel.encode() + b"\0" + (ROOT / rel).read_bytes())
    return h.hexdigest()[:16]
