# The reproduction report (`snakemake --report results/report.html`) and the run's provenance.
from modallock.provenance import config_hash, git_state

# Everything the other stages make; provenance is refreshed whenever any of it changes,
# or when the commit or the configuration changes (params trigger).
_PRODUCTS = list(ALL_TARGETS)


rule provenance:
    input:
        _PRODUCTS,
        code=package_sources("provenance"),
    output:
        report("results/provenance.json", category="0. Provenance", caption="../report/provenance.rst"),
    params:
        project_dir=workflow.basedir,
        config_sha256=config_hash(config),
        git=str(git_state(workflow.basedir)),
    log:
        "logs/report/provenance.log",
    script:
        "../scripts/provenance.py"


ALL_TARGETS.append("results/provenance.json")
