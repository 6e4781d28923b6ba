"""Rule `insilico_analyse`: one singer's recording through the analysis stage's own function."""
from modallock.analysis.stage import run_analyse_subject
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out, p = snakemake.output, snakemake.params
    run_analyse_subject(snakemake.wildcards.subject, p.folder, p.source, p.recordings, p.stimuli, p.analysis,
                        out.f0, out.glides, out.diagnostics, out.subject, out.textgrid, None, logger=log)
