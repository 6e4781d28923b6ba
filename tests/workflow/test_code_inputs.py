"""Code inputs follow the code: each rule depends on the package modules its script imports."""

import json
import modulefinder
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from modallock.codeinputs import _read, import_closure

from ..conftest import PROJECT

SCRIPTS = sorted((PROJECT / "workflow" / "scripts").glob("*.py"))
SRC = PROJECT / "src"
MODULES = sorted(p for p in (SRC / "modallock").rglob("*.py") if "__pycache__" not in p.parts)


def modulefinder_files(script: Path, src: Path = SRC) -> set[str]:
    """The package files the standard library's ModuleFinder sees ``script`` import (an
    independent reading of the byte code, every import statement, lazy ones included)."""
    finder = modulefinder.ModuleFinder(path=[str(src)])
    finder.run_script(str(script))
    return {
        str(Path(m.__file__)) for name, m in finder.modules.items() if name.split(".")[0] == "modallock" and m.__file__
    }


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_import_closure_matches_modulefinder(script):
    every_statement = set(import_closure(str(script), str(SRC), reachable_only=False))
    assert every_statement == modulefinder_files(script)
    reachable = set(import_closure(str(script), str(SRC)))
    assert reachable <= every_statement
    assert all(Path(f).resolve().is_relative_to(SRC.resolve()) for f in reachable)


def test_closure_refuses_a_folder_without_the_package(tmp_path):
    with pytest.raises(FileNotFoundError, match="run Snakemake from the project checkout"):
        import_closure(str(SCRIPTS[0]), str(tmp_path))


# A small package with each kind of lazy import: the closure must name exactly the modules
# that Python itself loads when the script runs.
FAKE_PACKAGE = {
    "__init__.py": """
        def __getattr__(name):
            if name == "Heavy":
                from .heavy import Heavy
                return Heavy
            raise AttributeError(name)
    """,
    "heavy.py": "class Heavy:\n    pass\n",
    "a.py": "A = 1\n",
    "b.py": "B = 1\n",
    "c.py": "C = 1\n",
    "d.py": "def d():\n    from . import e\n    return e.E\n",
    "e.py": "E = 1\n",
    "star.py": "from .d import *\n",
    "stage.py": """
        import logging
        from .d import d

        def run_one():
            from .a import A
            return helper() + A + d()

        def helper():
            from .c import C
            return C

        def run_two():
            from .b import B
            return B

        class Step:
            def go(self):
                from .e import E
                return E
    """,
}
SCRIPTS_AND_LOADED = {
    "from modallock.stage import run_one\nrun_one()\n": {"__init__", "stage", "a", "c", "d", "e"},
    "from modallock.stage import run_two\nrun_two()\n": {"__init__", "stage", "b", "d"},
    "from modallock.d import d\nd()\n": {"__init__", "d", "e"},
    "from modallock import Heavy\nHeavy()\n": {"__init__", "heavy"},
    "import modallock.stage\n": {"__init__", "stage", "a", "b", "c", "d", "e"},
    "from modallock.star import d\nd()\n": {"__init__", "star", "d", "e"},
}


@pytest.fixture
def fake_src(tmp_path):
    src = tmp_path / "src"
    (src / "modallock").mkdir(parents=True)
    for name, text in FAKE_PACKAGE.items():
        (src / "modallock" / name).write_text(textwrap.dedent(text))
    return src


@pytest.mark.parametrize("code", SCRIPTS_AND_LOADED, ids=range(len(SCRIPTS_AND_LOADED)))
def test_closure_follows_lazy_imports_only_from_reachable_functions(fake_src, code):
    script = fake_src.parent / "script.py"
    script.write_text(code)
    closure = {
        Path(f).stem if Path(f).name != "__init__.py" else "__init__"
        for f in import_closure(str(script), str(fake_src))
    }
    if code.startswith("import modallock.stage"):
        # a whole module imported: which of its functions run is not known, all are followed
        assert closure == SCRIPTS_AND_LOADED[code]
        return
    # what Python loads when it runs the script (the e of Step.go never runs here)
    probe = code + "import json, sys\nprint(json.dumps(sorted(m for m in sys.modules if m.startswith('modallock'))))\n"
    out = subprocess.run(
        [sys.executable, "-c", probe], env={"PYTHONPATH": str(fake_src)}, capture_output=True, text=True, check=True
    ).stdout
    loaded = {m.split(".", 1)[1] if "." in m else "__init__" for m in json.loads(out)}
    assert loaded == SCRIPTS_AND_LOADED[code]
    assert closure == loaded


PROBE = """
include: "Snakefile"
import json
from pathlib import Path

_found = {}
for _rule in workflow.rules:
    _code = list(_rule.input.code) if "code" in _rule.input._names else None
    _script = str(Path(_rule.basedir, _rule.script).resolve()) if _rule.script else None
    _found[_rule.name] = {"script": _script, "code": _code}
Path("parsed_rules.json").write_text(json.dumps(_found))
"""


@pytest.fixture(scope="module")
def parsed_rules(tmp_path_factory):
    """Every rule of the parsed workflow (a copy): its script and its ``code`` input."""
    from ..conftest import WorkflowCopy

    wf = WorkflowCopy(tmp_path_factory.mktemp("probe") / "wf")
    (wf.root / "probe.smk").write_text(PROBE)
    wf.run("-s", "probe.smk", "--list-rules")
    rules = json.loads((wf.root / "parsed_rules.json").read_text())
    return wf, rules


# Scripts of the analysis and simulation stages, renamed after their rules in those stages'
# own reshaping: empty this set when it is merged.
NOT_YET_RENAMED: set[str] = set()


@pytest.mark.workflow  # parsed_rules runs snakemake --list-rules
def test_every_script_is_named_after_its_rule(parsed_rules):
    _, rules = parsed_rules
    misnamed = {
        name: Path(r["script"]).name
        for name, r in rules.items()
        if r["script"] and Path(r["script"]).stem != name and name not in NOT_YET_RENAMED
    }
    assert not misnamed, f"name each script after its rule: {misnamed}"


@pytest.mark.workflow  # parsed_rules runs snakemake --list-rules
def test_every_rule_with_a_script_depends_on_its_own_scripts_closure(parsed_rules):
    wf, rules = parsed_rules
    scripted = {name: r for name, r in rules.items() if r["script"]}
    assert len(scripted) >= 21
    for name, rule in scripted.items():
        assert rule["code"] is not None, f"rule {name} has no code input"
        # named relative to the workflow: a project moved or copied keeps its results
        assert not any(Path(c).is_absolute() for c in rule["code"]), (name, rule["code"][:2])
        code = sorted(str(wf.root / c) for c in rule["code"])
        assert code == sorted(import_closure(rule["script"], str(wf.root / "src"))), name


@pytest.mark.workflow  # parsed_rules runs snakemake --list-rules
def test_editing_any_module_reruns_exactly_the_rules_whose_scripts_import_it(parsed_rules):
    """Over every module of the package: the rules whose inputs name it (so that an edit
    reruns them, Snakemake's mtime trigger) are exactly those whose script loads it."""
    wf, rules = parsed_rules
    src = wf.root / "src"
    scripted = {name: r for name, r in rules.items() if r["script"]}
    closures = {name: set(import_closure(r["script"], str(src))) for name, r in scripted.items()}
    used = set()
    for module in MODULES:
        copy = str(src / module.relative_to(SRC))
        rerun = {name for name, r in scripted.items() if copy in {str(wf.root / c) for c in r["code"]}}
        importers = {name for name, closure in closures.items() if copy in closure}
        assert rerun == importers, module
        used |= rerun and {module}
    # every module is run by some rule, but the parse-time helpers, the acceptance measures
    # that only studies/ and the tests run, and the report's browser check (tests, docs)
    not_run_by_rules = {
        SRC / "modallock" / name
        for name in (
            "codeinputs.py",
            "sheets.py",
            "config.py",
            "locks.py",
            "cluster.py",
            "reproduce.py",
            "reportfile.py",
            "analysis/accuracy.py",
            "insilico/accuracy.py",
            "formants/accuracy.py",
            "synthetic/lab.py",
            "simulator/acceptance.py",
            "simulator/threshold.py",
            "simulator/locking.py",
            "report/browser.py",
        )
    }
    unused = set(MODULES) - used - not_run_by_rules
    assert not unused, f"modules no rule's script imports: {sorted(str(m.relative_to(SRC)) for m in unused)}"


@pytest.mark.workflow
def test_plain_snakemake_loads_the_workflow_profile(workflow_copy):
    proc = workflow_copy.run("-n", "stage_stimuli")
    assert "Using workflow specific profile" in proc.stdout + proc.stderr


@pytest.mark.workflow
def test_editing_design_or_sounds_reruns_exactly_the_rules_whose_scripts_import_it(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "T01", "n_blocks": 1}])
    wf.update_config({"stimuli": {"sample_rate_hz": 16000}})
    wf.run("stage_stimuli")
    assert wf.planned_jobs("stage_stimuli") == {}
    stage1 = ("stimuli", "trial_list", "session_playback", "stimuli_figures")
    downstream = {"session_playback", "stimuli_figures"}  # they read the stimuli and the trial lists
    for module in (wf.package / "design.py", wf.package / "stimuli" / "sounds.py"):
        module.write_text(module.read_text() + "\n# an edit\n")
        planned = set(wf.planned_jobs("stage_stimuli")) - {"stage_stimuli"}
        expected = {
            rule
            for rule in stage1
            if str(module) in import_closure(str(wf.root / "workflow/scripts" / f"{rule}.py"), str(wf.root / "src"))
        }
        # a rule reruns when its own code changed or an input it reads was remade
        assert expected and expected <= planned <= expected | downstream, module
        if module.name == "sounds.py":
            assert "trial_list" not in planned  # the trial lists do not depend on the sound code
        wf.run("stage_stimuli")


def _closure_project(root: Path) -> tuple[Path, Path]:
    """A package with two modules and a script importing one of them."""
    pkg = root / "src" / "modallock"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("X = 1\n")
    (pkg / "b.py").write_text("Y = 2\n")
    scripts = root / "scripts"
    scripts.mkdir()
    (scripts / "run.py").write_text("from modallock import a\n")
    return root / "src", scripts


def test_closure_cache_is_reused_and_follows_a_replaced_module(tmp_path):
    import os
    import shutil

    from modallock.codeinputs import ClosureCache

    src, scripts = _closure_project(tmp_path)
    cache = tmp_path / ".snakemake" / "modallock" / "code_inputs.json"
    first = ClosureCache(str(scripts), str(src), cache)("run.py")
    assert [Path(f).name for f in first] == ["__init__.py", "a.py"]
    assert json.loads(cache.read_text())["closures"]["run.py"] == first

    # the next parse reads the closures from the cache, not the sources
    stored = json.loads(cache.read_text())
    stored["closures"]["run.py"] = ["from-the-cache"]
    cache.write_text(json.dumps(stored))
    assert ClosureCache(str(scripts), str(src), cache)("run.py") == ["from-the-cache"]

    # a.py replaced by a file with an older mtime (cp -p) that imports b: read again
    other = tmp_path / "other_a.py"
    other.write_text("from modallock import b\nX = 1\n")
    os.utime(other, (1_000_000_000, 1_000_000_000))
    shutil.copy2(other, src / "modallock" / "a.py")
    _read.cache_clear()  # a new parse is a new process
    import_closure.cache_clear()
    again = ClosureCache(str(scripts), str(src), cache)("run.py")
    assert [Path(f).name for f in again] == ["__init__.py", "a.py", "b.py"]


def test_closure_cache_works_without_a_writable_cache(tmp_path):
    from modallock.codeinputs import ClosureCache

    src, scripts = _closure_project(tmp_path)
    blocker = tmp_path / "file"
    blocker.write_text("")
    closure = ClosureCache(str(scripts), str(src), blocker / "code_inputs.json")("run.py")
    assert [Path(f).name for f in closure] == ["__init__.py", "a.py"]
