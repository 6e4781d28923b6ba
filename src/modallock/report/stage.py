"""File-to-file steps of the report (called by ``workflow/scripts/{paper_comparison,
report_headline,report_tables,report_figures,simulator_figure,provenance}.py``, one per rule).

Each imports what its rule needs inside the function, so that an edit to the figure code
does not rerun the comparison tables (see :mod:`modallock.codeinputs`).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

log = logging.getLogger(__name__)


def run_paper_comparison(
    table1_csv, lme_csv, ttests_csv, montecarlo_csv, out: dict[str, str | Path], z_within: float
) -> None:
    """Write ``table1``, ``table2``, ``ttests`` and ``montecarlo`` comparisons to the paths in ``out``.

    Every row carries ``z`` and its verdict (``z_within``: config ``report.agreement.z_within``).
    """
    import pandas as pd

    from .paper import compare_montecarlo, compare_table1, compare_table2, compare_ttests

    tables = {
        "table1": compare_table1(pd.read_csv(table1_csv), z_within),
        "table2": compare_table2(pd.read_csv(lme_csv), z_within),
        "ttests": compare_ttests(pd.read_csv(ttests_csv), z_within),
        "montecarlo": compare_montecarlo(pd.read_csv(montecarlo_csv), z_within),
    }
    for name, table in tables.items():
        Path(out[name]).parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(out[name], index=False)
    log.info("wrote %s", [str(out[name]) for name in tables])


def run_headline(
    comparisons: dict[str, str | Path],
    jumps_csv,
    physics_csv,
    subjects_sheet,
    subjects_csv,
    glides_csv,
    report_cfg: dict,
    headline_csv,
    headline_html,
) -> pd.DataFrame:
    """Rule ``report_headline``: the landing page's table (CSV) and its HTML fragment.

    ``comparisons``: the paths of ``table1``, ``table2``, ``ttests``, ``montecarlo`` (the
    ``paper_comparison`` outputs).
    """
    import pandas as pd

    from ..sheets import read_subjects
    from .headline import cohort_sentence, headline_table
    from .headline import headline_html as to_html

    read = {name: pd.read_csv(path) for name, path in comparisons.items()}
    table = headline_table(
        read["table1"],
        read["table2"],
        read["ttests"],
        read["montecarlo"],
        pd.read_csv(jumps_csv),
        pd.read_csv(physics_csv),
        report_cfg,
    )
    cohort = cohort_sentence(read_subjects(subjects_sheet), pd.read_csv(subjects_csv), pd.read_csv(glides_csv))
    Path(headline_csv).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(headline_csv, index=False)
    Path(headline_html).write_text(
        to_html(table, cohort, report_cfg["decimals"], float(report_cfg["agreement"]["z_within"])), encoding="utf-8"
    )
    log.info("headline: %d rows, verdicts %s", len(table), table["verdict"].value_counts().to_dict())
    return table


def run_report_tables(csvs: dict[str, str | Path], htmls: dict[str, str | Path], decimals: dict) -> None:
    """Rule ``report_tables``: every CSV of the report as an HTML table page (``htmls[name]`` from ``csvs[name]``)."""
    from .tables import write_table_pages

    write_table_pages(csvs, htmls, decimals)
    log.info("wrote %d table pages", len(htmls))


def run_report_figures(
    glides_csv,
    table1_csv,
    predicted_csv,
    sketch_rise_csv,
    sketch_fall_csv,
    jumps_csv,
    dr_by_condition_png,
    predicted_vs_observed_png,
    locking_sketch_png,
) -> None:
    """DR per subject and condition; predicted vs observed DR; the locking sketch (three PNGs)."""
    from .figures import plot_dr_by_condition, plot_locking_sketch, plot_predicted_vs_observed

    per_subject = plot_dr_by_condition(glides_csv, dr_by_condition_png)
    log.info("DR by condition: %d subject x condition cells", len(per_subject))
    table = plot_predicted_vs_observed(predicted_csv, table1_csv, predicted_vs_observed_png)
    log.info("predicted vs observed:\n%s", table.to_string())
    plot_locking_sketch(sketch_rise_csv, sketch_fall_csv, jumps_csv, locking_sketch_png)


def run_simulator_figure(simulated_csvs: list, jumps_csv, peer_csvs: list, figure_path) -> None:
    """Rule ``simulator_figure``: f0 against the command per simulator source and peer run, F1 marked."""
    from .figures import plot_f0_vs_command

    drawn = plot_f0_vs_command(list(simulated_csvs), jumps_csv, list(peer_csvs), figure_path)
    log.info("f0 against the command:\n%s", drawn.to_string(index=False))


def run_provenance(config: dict, project_dir, lock_txt, provenance_json) -> dict:
    """``results/provenance.json``: git state, config hash, versions and their difference from the lock."""
    from .provenance import collect

    record = collect(config, directory=project_dir, lock_path=lock_txt)
    with open(provenance_json, "w") as fh:
        json.dump(record, fh, indent=2)
    log.info("provenance: %s", record["git"])
    return record
