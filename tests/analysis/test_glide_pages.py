"""The per-subject glide pages: one legible page per condition, F1 drawn where it is known."""

import numpy as np
import pandas as pd
from PIL import Image

from modallock.analysis.figures import glide_pages
from modallock.design import CONDITIONS


def _glides(per_condition=3, f1_hz=None):
    rows, tracks, trial = [], [], 0
    for c in CONDITIONS:
        for _ in range(per_condition):
            trial += 1
            rows.append(
                {
                    "trial": trial,
                    "vowel": c.vowel,
                    "direction": c.direction,
                    "speed": c.speed,
                    "t_A": 0.5,
                    "t_B": 1.5,
                    "t_a": 0.9,
                    "t_b": 1.2,
                    "dr": 0.3,
                    "excluded": trial == 2,
                    "exclusion_reason": "not full" if trial == 2 else "",
                    "qualified": True,
                    **({"f1_hz": f1_hz[c.vowel]} if f1_hz else {}),
                }
            )
            t = np.arange(0.0, 2.0, 0.005)
            tracks.append(pd.DataFrame({"trial": trial, "time_s": t, "f0_hz": 200.0 * 2 ** (t / 1.5)}))
    return pd.DataFrame(rows), pd.concat(tracks, ignore_index=True)


def test_one_page_per_condition_at_a_legible_size(config, tmp_path):
    glides, f0 = _glides()
    paths = {c.label: tmp_path / f"{c.label}.png" for c in CONDITIONS}
    drawn = glide_pages("S1", f0, glides, config["stimuli"], config["analysis"], paths)
    assert drawn == {c.label: 3 for c in CONDITIONS}
    fig_cfg = config["analysis"]["figures"]
    for path in paths.values():
        image = Image.open(path)
        # 2.25 in per column at page_dpi: about 900 px for 4 columns, a palette PNG
        assert image.size[0] == round(2.25 * fig_cfg["page_columns"] * fig_cfg["page_dpi"])
        assert image.mode == "P" and path.stat().st_size < 120_000


def test_f1_is_drawn_where_the_glide_table_has_it(config, tmp_path):
    glides, f0 = _glides(per_condition=1)
    without = tmp_path / "without.png"
    with_f1 = tmp_path / "with.png"
    label = CONDITIONS[1].label  # an [i] condition: F1 = 310 Hz lies inside the plotted range
    glide_pages("S1", f0, glides, config["stimuli"], config["analysis"], {label: without})
    glides_f1, _ = _glides(per_condition=1, f1_hz={"i": 310.0, "a": 850.0})
    glide_pages("S1", f0, glides_f1, config["stimuli"], config["analysis"], {label: with_f1})
    a = np.asarray(Image.open(without).convert("RGB"), dtype=int)
    b = np.asarray(Image.open(with_f1).convert("RGB"), dtype=int)
    green = (b[..., 1] > 100) & (b[..., 0] < 80) & (b[..., 2] < 80)  # tab:green = (44, 160, 44)
    # one panel (about 190 px wide) crossed by the F1 line
    assert green.sum() > 150 and ((a[..., 1] > 100) & (a[..., 0] < 80) & (a[..., 2] < 80)).sum() < green.sum() / 10
