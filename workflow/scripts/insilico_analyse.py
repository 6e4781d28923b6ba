"""Rule `insilico_analyse`: one singer's recording through the analysis stage's own function."""

from modallock.analysis.stage import run_analyse_subject
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    o, p = snakemake.output, snakemake.params  # noqa: F821
    run_analyse_subject(  # the analysis stage's function, by its own parameter names
        subject=snakemake.wildcards.subject,  # noqa: F821
        folder=p.folder,
        source=p.source,
        recordings_cfg=p.recordings,
        stimuli_cfg=p.stimuli,
        analysis_cfg=p.analysis,
        f0_csv=o.f0,
        glides_csv=o.glides,
        diagnostics_csv=o.diagnostics,
        subject_csv=o.subject,
        textgrid=o.textgrid,
        logger=log,
    )
