"""Parsing the workflow stays light: the package modules the rule files import at parse time
load none of the heavy libraries the jobs need (every `snakemake -n` would pay for them)."""

import json
import re
import subprocess
import sys

import pytest

from ..conftest import PROJECT

RULE_FILES = [PROJECT / "Snakefile"] + sorted((PROJECT / "workflow" / "rules").glob("*.smk"))
#: what a job may load and a parse must not (each costs 0.1-0.6 s to import)
HEAVY = ("numba", "parselmouth", "matplotlib", "scipy", "statsmodels", "soundfile")
IMPORT = re.compile(r"^(?:from\s+(modallock[\w.]*)\s+import|import\s+(modallock[\w.]*))", re.M)


def parse_time_modules(rule_file):
    return sorted({a or b for a, b in IMPORT.findall(rule_file.read_text())})


def test_the_rule_files_import_the_package_at_parse_time():
    found = {f.name: parse_time_modules(f) for f in RULE_FILES}
    assert "modallock.codeinputs" in found["common.smk"] and "modallock.report.provenance" in found["report.smk"]


@pytest.mark.parametrize("rule_file", RULE_FILES, ids=lambda f: f.name)
def test_parse_time_imports_load_no_heavy_library(rule_file):
    modules = parse_time_modules(rule_file)
    # what Snakemake itself has loaded by the time it parses, then the rule file's imports
    code = (
        "import json, sys\nimport snakemake.api\nbefore = set(sys.modules)\n"
        + "".join(f"import {m}\n" for m in modules)
        + "print(json.dumps(sorted(set(sys.modules) - before)))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        env={"PYTHONPATH": str(PROJECT / "src"), "PATH": "/usr/bin:/bin"},
    ).stdout
    loaded = {m.split(".")[0] for m in json.loads(out)}
    assert not loaded & set(HEAVY), f"{rule_file.name}: {sorted(loaded & set(HEAVY))}"
