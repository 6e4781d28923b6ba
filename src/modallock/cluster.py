"""Checks of a run under the Slurm profile (profiles/slurm) before any job is submitted.

A wrong ``slurm_account`` is otherwise found only at submission, where
snakemake-executor-plugin-slurm 2.8 fails a plain job after ~20 s (removing its outputs) and
loses the error of a group job altogether (the run then waits for ever): docs/cluster.md.

This module is imported when the workflow is parsed: standard library only.
"""

from __future__ import annotations

import getpass
import shutil
import subprocess


def user_slurm_accounts(user: str | None = None) -> set[str] | None:
    """The Slurm accounts ``user`` (default: the current user) may charge, lower case.

    Returns
    -------
    set of str or None
        From ``sacctmgr``'s associations; None when they cannot be read (no ``sacctmgr``, no
        accounting database): then nothing can be checked.
    """
    if shutil.which("sacctmgr") is None:
        return None
    user = user or getpass.getuser()
    cmd = ["sacctmgr", "-n", "-P", "-s", "list", "user", user, "format=account"]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    accounts = {line.strip().lower() for line in proc.stdout.splitlines() if line.strip()}
    if proc.returncode != 0 or not accounts:
        return None
    return accounts


def invalid_accounts(requested: dict[str, str], valid: set[str]) -> dict[str, list[str]]:
    """Accounts of ``requested`` (rule -> ``slurm_account``) that are not in ``valid``.

    An entry may name several accounts separated by commas or spaces (as the plugin allows).

    Returns
    -------
    dict
        Each invalid account -> the sorted rules that ask for it; empty when all are valid.
    """
    bad: dict[str, list[str]] = {}
    for rule, entry in requested.items():
        for account in entry.replace(",", " ").split():
            if account.lower() not in valid:
                bad.setdefault(account, []).append(rule)
    return {account: sorted(rules) for account, rules in sorted(bad.items())}


def account_error(bad: dict[str, list[str]], valid: set[str]) -> str:
    """The message for ``invalid_accounts``' result: what is wrong, where, and the fix."""
    lines = []
    for account, rules in bad.items():
        where = ", ".join(rules) if len(rules) <= 5 else f"{len(rules)} rules: {', '.join(rules[:3])}, ..."
        lines.append(f"slurm_account '{account}' (asked for by {where}) is not one of your Slurm accounts.")
    lines.append(
        f"Your accounts: {', '.join(sorted(valid))}. Set slurm_account under default-resources in "
        "profiles/slurm/config.yaml to one of them (list them with "
        "`sacctmgr -n show assoc user=$USER format=account`)."
    )
    return "\n".join(lines)
