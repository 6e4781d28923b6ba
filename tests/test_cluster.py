"""The Slurm profile's account check (modallock.cluster), without a cluster."""

from modallock.cluster import account_error, invalid_accounts


def test_accounts_not_of_the_user_are_named_with_their_rules():
    valid = {"modallock", "root"}
    requested = {"simulate_glide": "ModalLock", "analyse_subject": "typo", "montecarlo_dr": "modallock, other"}
    assert invalid_accounts(requested, valid) == {"other": ["montecarlo_dr"], "typo": ["analyse_subject"]}
    assert invalid_accounts({"simulate_glide": "modallock root"}, valid) == {}


def test_the_message_names_the_account_the_key_the_file_and_the_valid_accounts():
    message = account_error({"typo": ["analyse_subject", "simulate_glide"]}, {"root", "modallock"})
    assert "slurm_account 'typo' (asked for by analyse_subject, simulate_glide)" in message
    assert "Your accounts: modallock, root" in message and "profiles/slurm/config.yaml" in message
    many = account_error({"typo": [f"rule{i}" for i in range(8)]}, {"root"})
    assert "asked for by 8 rules: rule0, rule1, rule2, ..." in many
