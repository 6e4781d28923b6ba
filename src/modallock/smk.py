"""Helpers for the thin scripts under ``workflow/scripts``.

Every script does::

    from modallock.smk import script_log
    with script_log(snakemake) as log:
        ...  # unpack snakemake.input/output/params, call the package

so that stdout, stderr and warnings go to the rule's ``log:`` file and a failure
shows its message on the console as well (not only "see the log").
"""

from __future__ import annotations

import logging
import sys
import traceback
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from pathlib import Path


@contextmanager
def script_log(snakemake):
    """Send the script's output to ``snakemake.log[0]``; yield a :class:`logging.Logger`."""
    path = Path(snakemake.log[0]) if len(snakemake.log) else None
    console = sys.__stderr__
    if path is None:
        yield logging.getLogger(f"modallock.{snakemake.rule}")
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", buffering=1) as fh, redirect_stderr(fh), redirect_stdout(fh):
        logging.basicConfig(stream=fh, level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s", force=True)
        logging.captureWarnings(True)
        log = logging.getLogger(f"modallock.{snakemake.rule}")
        try:
            yield log
        except Exception as exc:
            traceback.print_exc(file=fh)
            console.write(f"\nERROR in rule {snakemake.rule}: {exc}\n(full traceback in {path})\n")
            console.flush()
            raise


def progress(items, log: logging.Logger, label: str, total: int | None = None, every_s: float = 5.0):
    """Yield from ``items``, logging ``label: k/n (p %)`` at most every ``every_s`` seconds.

    For long loops inside one job (glides of a subject, simulated glides): the log shows
    progress without one line per item.
    """
    import time

    total = len(items) if total is None and hasattr(items, "__len__") else total
    last = time.monotonic()
    k = 0
    for k, item in enumerate(items, start=1):
        yield item
        now = time.monotonic()
        if now - last >= every_s:
            last = now
            log.info(
                "%s: %d/%s%s",
                label,
                k,
                total if total is not None else "?",
                f" ({100 * k / total:.0f} %)" if total else "",
            )
    log.info("%s: done, %d item(s)", label, k)
