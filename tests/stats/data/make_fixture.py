"""Regenerate glides_fixture.csv, the small fixed all.csv-like data set of the stats tests.

Run once (python tests/stats/data/make_fixture.py); the CSV is committed and the R
reference numbers (nlme_reference.csv, by nlme_reference.R) were computed from it, so
do not regenerate it unless you also rerun the R script.

Six qualified subjects (S1..S6) with 2 repetitions of each of the 8 conditions, a few
glides not full/excluded, one disqualified subject (S7, all rows not included), DR
= 1/3 + subject effect + vowel effect + noise, t_* consistent with DR on a 2 s glide.
"""

from itertools import product
from pathlib import Path

import numpy as np
import pandas as pd

rng = np.random.default_rng(4242)
rows = []
for s in range(1, 8):
    subject = f"S{s}"
    b = rng.normal(0, 0.03)
    trial = 0
    for _rep, (speed, direction, vowel) in product(range(2), product(("fast", "slow"), ("fall", "rise"), ("a", "i"))):
        trial += 1
        dr = 1 / 3 + b - 0.03 * (vowel == "i") + 0.01 * (direction == "rise") + rng.normal(0, 0.08)
        dr = float(np.clip(round(dr, 4), 0.0, 1.0))
        t_A = round(rng.uniform(0.3, 0.5), 4)
        t_B = round(t_A + rng.uniform(0.8, 1.2), 4)
        t_a = round(t_A + (t_B - t_A) * (1 - dr) / 2, 4)
        t_b = round(t_a + dr * (t_B - t_A), 4)
        qualified = s != 7
        full = not (s in (2, 5) and trial in (3, 11))
        excluded = s == 4 and trial == 6
        included = qualified and full and not excluded
        reason = "" if not excluded else "pitch halving"
        if not full:
            reason = "not full"
        rows.append(
            dict(
                subject=subject,
                trial=trial,
                vowel=vowel,
                direction=direction,
                speed=speed,
                full=full,
                excluded=excluded,
                exclusion_reason=reason,
                qualified=qualified,
                included=included,
                t_A=t_A,
                t_B=t_B,
                t_a=t_a,
                t_b=t_b,
                dr=dr if full else np.nan,
            )
        )
df = pd.DataFrame(rows)
df.to_csv(Path(__file__).with_name("glides_fixture.csv"), index=False)
print(df["included"].sum(), "included of", len(df))
