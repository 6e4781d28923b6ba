"""Rule `glide_figure`: each glide's f0 with reference, critical frequencies, DR intervals, F1 and its crossings
(an overview of all glides and one page per condition)."""
from modallock.analysis.stage import run_glide_figure
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    i, o, p = snakemake.input, snakemake.output, snakemake.params
    run_glide_figure(
        subject=snakemake.wildcards.subject,
        f0_csv=i.f0,
        glides_csv=i.glides,
        stimuli_cfg=p.stimuli,
        analysis_cfg=p.analysis,
        png=o.overview,
        pages={name: path for name, path in o.items() if name != "overview"},
        f1_csv=i.f1,
        logger=log,
    )
