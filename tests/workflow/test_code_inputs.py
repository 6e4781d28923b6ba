"""Code inputs follow the code: each rule depends on the package modules its script imports."""

import modulefinder
from pathlib import Path

import pytest

from modallock.codeinputs import import_closure

from ..conftest import PROJECT

SCRIPTS = sorted((PROJECT / "workflow" / "scripts").glob("*.py"))
SRC = PROJECT / "src"


def modulefinder_files(script: Path) -> set[str]:
    """The package files the standard library's ModuleFinder sees ``script`` import (an
    independent reading of the byte code, lazy imports included)."""
    finder = modulefinder.ModuleFinder(path=[str(SRC)])
    finder.run_script(str(script))
    return {str(Path(m.__file__)) for name, m in finder.modules.items()
            if name.split(".")[0] == "modallock" and m.__file__}


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_import_closure_matches_modulefinder(script):
    closure = set(import_closure(str(script), str(SRC)))
    assert closure == modulefinder_files(script)
    assert all(Path(f).resolve().is_relative_to(SRC.resolve()) for f in closure)


def test_closure_refuses_a_folder_without_the_package(tmp_path):
    with pytest.raises(FileNotFoundError, match="run Snakemake from the project checkout"):
        import_closure(str(SCRIPTS[0]), str(tmp_path))


@pytest.mark.workflow
def test_plain_snakemake_loads_the_workflow_profile(workflow_copy):
    proc = workflow_copy.run("-n", "stage_stimuli")
    assert "Using workflow specific profile" in proc.stdout + proc.stderr


@pytest.mark.workflow
def test_editing_design_reruns_exactly_the_rules_whose_scripts_import_it(workflow_copy):
    wf = workflow_copy
    wf.write_subjects([{"subject_id": "T01", "n_blocks": 1}])
    wf.update_config({"stimuli": {"sample_rate_hz": 16000}})
    wf.run("stage_stimuli")
    assert wf.planned_jobs("stage_stimuli") == {}
    design = wf.package / "design.py"
    design.write_text(design.read_text() + "\n# an edit to the design\n")
    planned = set(wf.planned_jobs("stage_stimuli")) - {"stage_stimuli"}
    stage1 = {"stimuli": "make_stimuli", "trial_list": "make_trial_list",
              "session_playback": "make_session", "stimuli_figures": "stimuli_figures"}
    expected = {rule for rule, script in stage1.items()
                if str(design) in {f.replace(str(PROJECT / "src"), str(wf.root / "src"))
                                   for f in modulefinder_files(PROJECT / "workflow/scripts" / f"{script}.py")}}
    # a rule reruns when its own code changed or an input it reads was remade
    assert expected and expected <= planned
    direct_or_downstream = expected | {"session_playback", "stimuli_figures"}
    assert planned <= direct_or_downstream
