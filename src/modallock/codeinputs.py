"""Code inputs of the workflow's rules, derived from each script's import closure.

Snakemake reruns a ``script:`` job when the script changes, not when a package module it
imports changes. Every rule therefore lists, as its ``code`` input, the package modules
its script imports, directly or through other package modules, found by reading the
sources with :mod:`ast` (nothing is imported). The files are those of the workflow's own
``src/`` folder: the checkout that runs, not whichever copy of the package is installed.

An import inside a function (a lazy import) runs only when that function runs. The
closure follows it only from the functions the importer can reach: the names it imports
from the module, the functions those call in the same module, and the module's
``__getattr__`` for a name the module does not define. So each stage's rule-facing
``stage.py`` can hold one function per rule, each importing what its rule needs, and an
edit to one module of a stage reruns only the rules that call it. ``reachable_only=False``
follows every import statement, as :mod:`modulefinder` does.

This module is imported when the workflow is parsed: it stays light (standard library only).
"""

from __future__ import annotations

import ast
import json
import os
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

PACKAGE = "modallock"

#: an import request: (dotted module, the names taken from it, or None for the whole module)
Request = tuple[str, "frozenset[str] | None"]


@dataclass
class _Definition:
    """A top-level function or class: the imports inside it and the names it refers to."""

    requests: list[Request] = field(default_factory=list)
    names: set[str] = field(default_factory=set)


@dataclass
class _ModuleReading:
    """What one source file runs on import, and what each of its top-level names needs."""

    top: list[Request] = field(default_factory=list)  # modules whose top level runs on import
    top_names: set[str] = field(default_factory=set)  # names used by module-level code
    bound: set[str] = field(default_factory=set)  # names bound at module level
    bindings: dict[str, list[Request]] = field(default_factory=dict)  # imported name -> what using it needs
    definitions: dict[str, _Definition] = field(default_factory=dict)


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


def _in_package(name: str) -> bool:
    return name == PACKAGE or name.startswith(PACKAGE + ".")


def _requests(node: ast.AST, module: str | None, is_package: bool) -> list[Request]:
    """The package modules one import statement names, each with the names it takes."""
    if isinstance(node, ast.Import):
        # `import a.b` binds `a`: which of a.b's functions are used later is not known
        return [(alias.name, None) for alias in node.names if _in_package(alias.name)]
    if not isinstance(node, ast.ImportFrom):
        return []
    if node.level:
        if module is None:
            return []
        parts = module.split(".")
        # from . import x inside package a.b (file a/b/__init__.py) is a.b.x;
        # inside module a.b.c it is a.b.x
        keep = len(parts) - node.level + (1 if is_package else 0)
        base = ".".join(parts[:keep])
        origin = f"{base}.{node.module}" if node.module else base
    else:
        origin = node.module or ""
    if not _in_package(origin):
        return []
    names = frozenset(alias.name for alias in node.names)
    if "*" in names:
        return [(origin, None)]
    # "from a import b" may name the submodule a.b (the whole of it) or an attribute of a
    return [(origin, names)] + [(f"{origin}.{name}", None) for name in sorted(names)]


def _bound_names(node: ast.stmt) -> set[str]:
    if isinstance(node, (ast.Import, ast.ImportFrom)):
        return {(a.asname or a.name).split(".")[0] for a in node.names}
    if isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
        targets = node.targets if isinstance(node, ast.Assign) else [node.target]
        return {n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name)}
    return set()


def _module_level_import(node: ast.AST, module: str | None, is_package: bool, reading: _ModuleReading) -> None:
    """A module-level import runs the imported modules' top level; what the imported names
    need beyond that is followed only where a reachable function uses the name."""
    requests = _requests(node, module, is_package)
    reading.top += [(name, frozenset()) for name, _ in requests]
    if isinstance(node, ast.Import):
        for alias, request in zip([a for a in node.names if _in_package(a.name)], requests):
            local = alias.asname or alias.name.split(".")[0]
            reading.bindings.setdefault(local, []).append(request)
    elif requests and requests[0][1] is None:
        reading.top.append(requests[0])  # `from x import *`: every name of x may be used
    elif requests:
        origin = requests[0][0]
        for alias in node.names:
            needs = [(origin, frozenset({alias.name})), (f"{origin}.{alias.name}", None)]
            reading.bindings.setdefault(alias.asname or alias.name, []).extend(needs)


@cache
def _read(path: Path, module: str | None) -> _ModuleReading:
    """Read one file's imports: those that run on import, and those inside each definition."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    is_package = path.name == "__init__.py"
    reading = _ModuleReading()

    def body_requests(nodes) -> tuple[list[Request], set[str]]:
        requests, names = [], set()
        for stmt in nodes:
            for node in ast.walk(stmt):
                requests += _requests(node, module, is_package)
                if isinstance(node, ast.Name):
                    names.add(node.id)
        return requests, names

    for stmt in tree.body:
        if isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            # decorators, default values and base classes run when the module is imported
            eager = list(stmt.decorator_list)
            if isinstance(stmt, ast.ClassDef):
                eager += stmt.bases + [k.value for k in stmt.keywords]
                eager += [s for s in stmt.body if isinstance(s, (ast.Import, ast.ImportFrom))]
            else:
                eager += stmt.args.defaults + [d for d in stmt.args.kw_defaults if d is not None]
            requests, names = body_requests(eager)
            reading.top += requests
            reading.top_names |= names
            requests, names = body_requests(stmt.body)
            reading.definitions[stmt.name] = _Definition(requests, names)
            reading.bound.add(stmt.name)
            continue
        for node in ast.walk(stmt):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                _module_level_import(node, module, is_package, reading)
            elif isinstance(node, ast.Name):
                reading.top_names.add(node.id)
        reading.bound |= _bound_names(stmt)
    return reading


@cache
def import_closure(script: str, src_dir: str, reachable_only: bool = True) -> tuple[str, ...]:
    """Sorted source files of the package modules ``script`` imports, transitively.

    Parameters
    ----------
    script : str
        Path of a workflow script (or any Python file); all of it runs.
    src_dir : str
        The folder that holds the package (``<workflow>/src``).
    reachable_only : bool
        Follow an import inside a function only if the importer can reach the function
        (see the module docstring); False follows every import statement.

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
    files: dict[str, Path] = {}  # module -> file, for every module whose top level runs
    included: dict[str, set[str]] = {}  # module -> names followed so far
    pending: list[Request] = []

    def follow(module: str, names) -> None:
        """Follow what the module's names ``names`` need: definitions, imported names."""
        reading = _read(files[module], module)
        done = included.setdefault(module, set())
        todo = list(names)
        while todo:
            name = todo.pop()
            if name in done:
                continue
            done.add(name)
            if name in reading.definitions:
                pending.extend(reading.definitions[name].requests)
                todo += reading.definitions[name].names
            elif name in reading.bindings:
                pending.extend(reading.bindings[name])

    script_reading = _read(Path(script), None)
    pending += [r for requests in script_reading.bindings.values() for r in requests]
    pending += script_reading.top + [r for d in script_reading.definitions.values() for r in d.requests]
    while pending:
        module, names = pending.pop()
        for parent in _with_parents(module):
            if parent not in files:
                file = _module_file(src, parent)
                if file is None:
                    break  # an attribute imported from a module, not a module
                files[parent] = file
                reading = _read(file, parent)
                pending.extend(reading.top)
                follow(
                    parent, reading.top_names if reachable_only else set(reading.definitions) | set(reading.bindings)
                )
        if module not in files:
            continue
        reading = _read(files[module], module)
        if names is None or not reachable_only:
            wanted = set(reading.definitions) | set(reading.bindings)
        else:
            wanted = set(names)
            attributes = {n for n in names if _module_file(src, f"{module}.{n}") is None}
            if any(n not in reading.bound for n in attributes):
                wanted.add("__getattr__")  # PEP 562: a name the module does not define
        follow(module, wanted)
    return tuple(sorted(str(p) for p in set(files.values())))


def source_fingerprint(folders: list[str]) -> str:
    """(size, mtime, ctime, inode) of every ``*.py`` under ``folders``, as one string.

    Any edit, replacement (``cp -p`` keeps the mtime but not the ctime or the inode),
    addition or removal of a source file changes it.
    """
    entries = []
    for folder in folders:
        for path in sorted(Path(folder).rglob("*.py")):
            st = path.stat()
            entries.append(f"{path}:{st.st_size}:{st.st_mtime_ns}:{st.st_ctime_ns}:{st.st_ino}")
    return "\n".join(entries)


class ClosureCache:
    """:func:`import_closure` of a workflow's scripts, remembered across parses.

    Every Snakemake process parses the workflow (on a cluster, every job does, twice), and
    reading the package's sources is a good part of a parse. The closures are kept in a
    JSON file under ``.snakemake`` and reused while no source file of ``src_dir`` or of the
    scripts' folder changed (:func:`source_fingerprint`); unwritable, they are computed
    every time.

    Parameters
    ----------
    scripts_dir, src_dir : str
        The workflow's scripts folder and the folder that holds the package.
    cache_path : str or Path
        The JSON file.
    """

    def __init__(self, scripts_dir: str, src_dir: str, cache_path: str | Path):
        self.src_dir = src_dir
        self.scripts_dir = scripts_dir
        self.cache_path = Path(cache_path)
        self.fingerprint = source_fingerprint([src_dir, scripts_dir])
        try:
            stored = json.loads(self.cache_path.read_text())
        except (OSError, ValueError):
            stored = {}
        self.closures = stored.get("closures", {}) if stored.get("fingerprint") == self.fingerprint else {}

    def __call__(self, script: str) -> list[str]:
        """The closure of ``script`` (a file name in the scripts folder)."""
        if script not in self.closures:
            path = str(Path(self.scripts_dir, script))
            self.closures[script] = list(import_closure(path, self.src_dir))
            self._write()
        return list(self.closures[script])

    def _write(self) -> None:
        try:
            self.cache_path.parent.mkdir(parents=True, exist_ok=True)
            tmp = self.cache_path.with_name(f"{self.cache_path.name}.tmp{os.getpid()}")
            tmp.write_text(json.dumps({"fingerprint": self.fingerprint, "closures": self.closures}))
            tmp.replace(self.cache_path)
        except OSError:
            pass
