"""Code inputs of the workflow's rules, derived from each script's import closure.

Snakemake reruns a ``script:`` job when the script changes, not when a package module it
imports changes. Every rule therefore lists, as its ``code`` input, the package modules
its script imports, directly or through other package modules, found by reading the
sources with :mod:`ast` (nothing is imported). The files are those of the workflow's own
``src/`` folder: the checkout that runs, not whichever copy of the package is installed.

This module is imported when the workflow is parsed: it stays light (standard library only).
"""

from __future__ import annotations

import ast
from functools import lru_cache
from pathlib import Path

PACKAGE = "modallock"


def _module_file(src_dir: Path, module: str) -> Path | None:
    """The source file of ``module`` (dotted) under ``src_dir``, or None if it is not there."""
    base = src_dir.joinpath(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _with_parents(module: str) -> list[str]:
    """``a.b.c`` -> ``[a, a.b, a.b.c]``: importing a module runs its packages' ``__init__``."""
    parts = module.split(".")
    return [".".join(parts[: k + 1]) for k in range(len(parts))]


# cached: the scripts share most of their modules, and every Slurm job parses the workflow
# again (the 21 scripts read 213 files uncached, 63 distinct ones)
@lru_cache(maxsize=None)
def _imported_modules(path: Path, module: str | None) -> frozenset[str]:
    """Package modules named by the import statements of one file (lazy imports included)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    is_package = path.name == "__init__.py"
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if module is None:
                    continue
                parts = module.split(".")
                # from . import x inside package a.b (file a/b/__init__.py) is a.b.x;
                # inside module a.b.c it is a.b.x
                keep = len(parts) - node.level + (1 if is_package else 0)
                base = ".".join(parts[:keep])
                origin = f"{base}.{node.module}" if node.module else base
            else:
                origin = node.module or ""
            # "from a import b" may name the submodule a.b or an attribute of a
            names = [origin] + [f"{origin}.{alias.name}" for alias in node.names]
        else:
            continue
        found.update(n for n in names if n == PACKAGE or n.startswith(PACKAGE + "."))
    return frozenset(found)


@lru_cache(maxsize=None)
def import_closure(script: str, src_dir: str) -> tuple[str, ...]:
    """Sorted source files of the package modules ``script`` imports, transitively.

    Parameters
    ----------
    script : str
        Path of a workflow script (or any Python file).
    src_dir : str
        The folder that holds the package (``<workflow>/src``).

    Returns
    -------
    tuple of str
        Files under ``src_dir``, each package's ``__init__.py`` included.

    Raises
    ------
    FileNotFoundError
        If ``src_dir`` holds no package: the workflow must run from its checkout.
    """
    src = Path(src_dir)
    if not (src / PACKAGE / "__init__.py").is_file():
        raise FileNotFoundError(
            f"{src / PACKAGE} not found: the workflow's rules depend on the package sources in "
            f"its own src/ folder; run Snakemake from the project checkout (or a full copy of it)"
        )
    seen: dict[str, Path] = {}
    pending = [(Path(script), None)]
    while pending:
        path, module = pending.pop()
        for name in _imported_modules(path, module):
            for parent in _with_parents(name):
                if parent in seen:
                    continue
                file = _module_file(src, parent)
                if file is None:
                    continue  # an attribute imported from a module, not a module
                seen[parent] = file
                pending.append((file, parent))
    return tuple(sorted(str(p) for p in set(seen.values())))
