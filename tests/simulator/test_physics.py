"""Physics diagnostics on cases with known answers, and the interactive source's flow law."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from modallock.simulator import diagnostics
from modallock.simulator.model import VowelModel, variant_config
from modallock.simulator.sources import interactive
from modallock.simulator.tract import AreaFunction, assemble, cn_step, crank_nicolson, energy


def test_closed_lossless_tract_takes_exactly_the_work_done_on_it():
    """θ = ∞ (closed lips), no loss: the work ∫ p_c U dt equals the tract's acoustic energy."""
    rho, c, dt = 1.2, 350.0, 2e-5
    area = AreaFunction("t", np.full(10, 0.016), np.linspace(3e-4, 1e-4, 10))
    fem = assemble(area, 40, c)
    cn = crank_nicolson(fem, np.inf, dt, inlet_gain=1.0)
    n = 4000
    t = dt * np.arange(n + 1)
    flow_velocity = 0.8 * np.sin(2 * np.pi * 310 * t) ** 2 * np.exp(-t / 0.03)  # m/s at the inlet
    psi, pi = np.zeros(fem.n_nodes), np.zeros(fem.n_nodes)
    work = np.empty_like(psi)
    p_c = np.zeros(n + 1)
    for k in range(n):
        cn_step(
            psi,
            pi,
            flow_velocity[k],
            flow_velocity[k + 1],
            cn.b_diag,
            cn.b_off,
            cn.k_diag,
            cn.k_off,
            cn.s_sub,
            cn.s_cprime,
            cn.s_inv,
            cn.s_low,
            dt,
            cn.c2,
            cn.source_gain,
            work,
        )
        p_c[k + 1] = rho * pi[0]
    volume_flow = fem.area_glottis_m2 * flow_velocity
    stored = rho / c**2 * energy(fem, psi, pi)  # J
    done = diagnostics.work_j(p_c, volume_flow, dt)
    assert stored > 1e-9
    assert done == pytest.approx(stored, rel=1e-9)


def test_with_no_counter_pressure_the_lungs_power_is_p_sub_times_the_flow_and_the_tract_gets_none():
    rng = np.random.default_rng(3)
    flow = 1e-4 * (1 + rng.random(1001))
    p_sub = 610.0
    lung = diagnostics.interval_mean_power(np.full(flow.size, p_sub), flow)
    assert lung == pytest.approx(p_sub * np.mean(0.5 * (flow[1:] + flow[:-1])), rel=1e-12)
    ratios = diagnostics.power_ratios(np.zeros_like(flow), flow, p_sub, 100)
    assert np.all(ratios == 0.0)


def test_power_ratio_of_a_counter_pressure_in_phase_with_the_flow():
    """U = U0 (1 + sin), p_c = P0 sin: mean(p_c U) = P0 U0 / 2, mean(p_sub U) = p_sub U0."""
    t = np.arange(20000) / 50000.0
    u0, p0, p_sub = 2e-4, 300.0, 600.0
    flow = u0 * (1 + np.sin(2 * np.pi * 250 * t))
    p_c = p0 * np.sin(2 * np.pi * 250 * t)
    ratios = diagnostics.power_ratios(p_c, flow, p_sub, 2000)  # 40 ms windows, 10 periods each
    np.testing.assert_allclose(ratios, p0 / (2 * p_sub), rtol=1e-3)
    assert diagnostics.windowed_rms(p_c, 2000) == pytest.approx(np.full(10, p0 / np.sqrt(2)), rel=1e-3)


def test_velocity_overlap_damping_and_limit_fraction():
    flow = np.array([0.0, 1e-5, 6e-5, 0.0])
    opening = np.array([-2e-4, 1e-4, 2e-4, 0.0])
    v = diagnostics.particle_velocity(flow, opening, 0.01, 0.0)
    np.testing.assert_allclose(v, [0.0, 10.0, 30.0, 0.0])
    assert diagnostics.bernoulli_limit(600.0, 1.2) == pytest.approx(np.sqrt(1000.0))
    assert diagnostics.fold_overlap_max_mm(opening) == pytest.approx(0.2)
    # one mass m on a spring k, damper β: ζ = β / (2 sqrt(k m)); ζ ∝ 1/√P
    m, k, beta = np.eye(2) * 1e-4, np.diag([100.0, 400.0]), np.array([0.002, 0.002])
    zeta = diagnostics.damping_ratio(beta, np.array([1.0, 4.0]), m, k)
    np.testing.assert_allclose(zeta, [0.002 / (2 * np.sqrt(100 * 1e-4)), 0.002 / (2 * np.sqrt(400 * 1e-4))])
    assert diagnostics.beta_limit_fraction(np.array([1e-4, 0.5, 1.0, 0.3]), 1e-4, 1.0, True) == 0.5
    assert diagnostics.beta_limit_fraction(np.array([1e-4, 1e-4]), 1e-4, 1.0, False) == 0.0


def test_chaos_and_step_differences():
    a = np.array([300.0, 310.0, np.nan, 330.0])
    b = np.array([300.0, 318.0, np.nan, np.nan])
    assert diagnostics.chaos_difference(a, b, 1.0) == (8.0, 2)
    row = {"n_jumps": 1, "jump_from_hz": 490.0, "jump_to_hz": 610.0, "lock_f0_hz": 640.0}
    assert diagnostics.step_difference(row, dict(row, jump_to_hz=613.5)) == pytest.approx(3.5)
    assert diagnostics.step_difference(row, dict(row, n_jumps=0)) == np.inf
    none = {"n_jumps": 0, "jump_from_hz": np.nan, "jump_to_hz": np.nan, "lock_f0_hz": np.nan}
    assert diagnostics.step_difference(none, none) == 0.0


def test_interactive_flow_through_a_fixed_opening_is_the_root_of_the_steady_balance():
    """Rigid glottis, p_c = 0: backward Euler converges to p_sub = R U + K U² and the
    lungs' power p_sub U is exactly what the glottis dissipates."""
    mu, rho, kt, length, h = 1.85e-5, 1.2, 1.37, 5e-3, 0.012
    d1, d2 = 0.3e-3, 1.0e-3
    cv, ci, ck = 6 * mu * length / h, rho * length / h, 0.5 * kt * rho / h**2
    inertance, resistance, kinetic = interactive.wedge_coefficients(d1, d2, cv, ci, ck)
    assert resistance == pytest.approx(12 * mu / h * length * (d1 + d2) / (2 * d1**2 * d2**2))
    assert inertance == pytest.approx(rho * length * np.log(d2 / d1) / (h * (d2 - d1)))
    p_sub, u = 610.0, 0.0
    for _ in range(20000):
        u = interactive.flow_step(u, d1, d2, p_sub, 0.0, 1 / 2e-5, cv, ci, ck)
    root = (-resistance + np.sqrt(resistance**2 + 4 * kinetic * p_sub)) / (2 * kinetic)
    assert u == pytest.approx(root, rel=1e-9)
    assert p_sub * u == pytest.approx(resistance * u**2 + kinetic * u**3, rel=1e-9)
    # the exit velocity of a loss-free (R → 0) steady jet is the Bernoulli speed over k_t
    assert np.sqrt(p_sub / kinetic) / (h * d1) == pytest.approx(diagnostics.bernoulli_limit(p_sub, rho) / np.sqrt(kt))


def test_momentum_form_conserves_i_u_without_drive_and_loss_and_matches_the_fixed_form_on_a_rigid_opening():
    """d(I U)/dt = 0 (no drive, no loss): the momentum I U is carried over exactly while the
    wedge narrows, so U grows as 1/I; on a rigid opening the momentum form is the fixed one."""
    rho, length, h = 1.2, 5e-3, 0.012
    ci = rho * length / h
    d1_old, d1_new, d2 = 0.3e-3, 0.2e-3, 1.0e-3
    i_old = interactive.wedge_coefficients(d1_old, d2, 0.0, ci, 0.0)[0]
    i_new = interactive.wedge_coefficients(d1_new, d2, 0.0, ci, 0.0)[0]
    u_old = 1e-4
    u, phi = interactive.momentum_step(i_old * u_old, d1_new, d2, 0.0, 0.0, 5e4, 0.0, ci, 0.0)
    assert phi == pytest.approx(i_old * u_old, rel=1e-12)
    assert u == pytest.approx(u_old * i_old / i_new, rel=1e-12) and u < u_old  # the narrower gap has more inertance
    cv, ck = 6 * 1.85e-5 * length / h, 0.5 * 1.37 * rho / h**2
    i_r = interactive.wedge_coefficients(d1_old, d2, cv, ci, ck)[0]
    u_fixed = interactive.flow_step(u_old, d1_old, d2, 700.0, 3e5, 5e4, cv, ci, ck)
    u_mom, _ = interactive.momentum_step(i_r * u_old, d1_old, d2, 700.0, 3e5, 5e4, cv, ci, ck)
    assert u_mom == pytest.approx(u_fixed, rel=1e-12)
    assert interactive.momentum_step(1e-6, -1e-5, d2, 610.0, 0.0, 5e4, cv, ci, ck) == (0.0, 0.0)


def test_velocity_over_drive_uses_the_pressure_driving_the_flow_at_each_instant():
    """A steady jet with k_t = 1 under p_sub − p_c reaches exactly sqrt(2 (p_sub − p_c)/ρ);
    a negative p_c adds to the drive, a positive one is not counted."""
    rho, p_sub = 1.2, 600.0
    p_c = np.array([-400.0, 0.0, 300.0])
    v = np.sqrt(2 * (p_sub - p_c) / rho)  # the loss-free jets of these drives
    assert diagnostics.driven_velocity_ratio(v[:2], p_c[:2], p_sub, rho) == pytest.approx(1.0, rel=1e-12)
    # at p_c = +300 Pa the jet is slower than the p_sub limit: the ratio is v / sqrt(2 p_sub/ρ)
    assert diagnostics.driven_velocity_ratio(v[2:], p_c[2:], p_sub, rho) == pytest.approx(np.sqrt(0.5), rel=1e-12)
    # ignoring p_c (a source that does not see it) gives the p_sub limit: 1000/600 of the drive
    assert diagnostics.driven_velocity_ratio(v[:1], np.zeros(1), p_sub, rho) == pytest.approx(np.sqrt(1000 / 600))


def test_closed_glottis_passes_no_flow():
    assert interactive.flow_step(1e-4, -1e-5, 1e-3, 610.0, 0.0, 5e4, 1e-8, 0.5, 4.0) == 0.0


def test_interactive_source_never_gives_the_tract_more_than_the_lungs(config):
    """Steady P, with feedback: the energy flows lungs → glottis → tract, never the reverse."""
    sim = variant_config(config["simulator"], "interactive")
    model = VowelModel(sim, "oe")
    res = model.simulate(np.full(int(0.4 / model.dt) + 1, 2.0), feedback=True)
    keep = slice(int(0.2 / model.dt), None)
    ratios = diagnostics.power_ratios(
        res.counter_pressure_pa[keep], res.glottal_flow_m3_s[keep], model.p_sub, int(0.05 / model.dt)
    )
    assert 0.0 < np.nanmax(ratios) <= 1.0


def test_comparison_takes_any_list_of_jumps_tables(tmp_path):
    """A peer synthesiser's table (jumps.csv columns + source, no physics rows) joins the variants."""
    from modallock.simulator.comparison import COMPARISON_COLUMNS, comparison_table
    from modallock.simulator.jumps import JUMPS_CSV_COLUMNS

    base = {c: np.nan for c in JUMPS_CSV_COLUMNS}
    ours = pd.DataFrame(
        [
            dict(
                base,
                glide="oe_rise",
                source="paper",
                direction="rise",
                f1_hz=647.0,
                n_jumps=1,
                jump_from_hz=492.0,
                jump_to_hz=614.0,
                lock_f0_hz=651.0,
                phi_hz=135.0,
            )
        ]
    )
    peer = pd.DataFrame(
        [
            dict(
                base,
                glide="vtl_rise",
                source="vtl",
                direction="rise",
                f1_hz=318.0,
                n_jumps=1,
                jump_from_hz=325.0,
                jump_to_hz=440.0,
                lock_f0_hz=325.0,
            )
        ]
    )
    ours.to_csv(tmp_path / "jumps.csv", index=False)
    peer.to_csv(tmp_path / "vtl.csv", index=False)
    pd.DataFrame(
        [
            {
                "glide": "oe_rise",
                "source": "paper",
                "passes": False,
                "failed": "power_ratio",
                "operating_point": "oe areas x0.1565",
            }
        ]
    ).to_csv(tmp_path / "physics.csv", index=False)
    table = comparison_table(
        [pd.read_csv(tmp_path / "jumps.csv"), pd.read_csv(tmp_path / "vtl.csv")], pd.read_csv(tmp_path / "physics.csv")
    )
    assert list(table.columns) == list(COMPARISON_COLUMNS)
    assert list(table["source"]) == ["paper", "vtl"]
    np.testing.assert_allclose(table["jump_hz"], [122.0, 115.0])
    assert table["lock_over_f1"].iloc[1] == pytest.approx(325.0 / 318.0)
    assert table["physics_failed"].iloc[0] == "power_ratio" and pd.isna(table["physics_passes"].iloc[1])
    from modallock.simulator.stage import run_comparison

    run_comparison(
        [tmp_path / "jumps.csv", tmp_path / "vtl.csv"], tmp_path / "physics.csv", tmp_path / "c.csv", tmp_path / "c.md"
    )
    lines = (tmp_path / "c.md").read_text().splitlines()
    assert lines[0].startswith("| source | glide |") and len(lines) == 4 and "| vtl | vtl_rise |" in lines[3]
    # a table without the source column is refused, naming its file
    peer.drop(columns="source").to_csv(tmp_path / "nosource.csv", index=False)
    with pytest.raises(ValueError, match=r"nosource\.csv: a jumps table needs a 'source' column"):
        run_comparison(
            [tmp_path / "jumps.csv", tmp_path / "nosource.csv"],
            tmp_path / "physics.csv",
            tmp_path / "c.csv",
            tmp_path / "c.md",
        )


def test_variant_overrides_merge_and_a_misspelt_key_is_named(config):
    sim = config["simulator"]
    inter = variant_config(sim, "interactive")
    assert inter["source"] == "interactive" and "variants" not in inter
    assert inter["tract"]["vowels"]["oe"]["area_scale"] == 1.0 and sim["tract"]["vowels"]["oe"]["area_scale"] != 1.0
    assert inter["tract"]["vowels"]["i"] == sim["tract"]["vowels"]["i"]  # untouched entries kept
    assert variant_config(sim, "paper")["folds"] == sim["folds"]
    bad = dict(sim, variants={"interactive": {"folds": {"h0mm": 1.0}}})
    with pytest.raises(KeyError, match=r"simulator\.variants\.interactive\.folds\.h0mm"):
        variant_config(bad, "interactive")
    with pytest.raises(KeyError, match="vtl"):
        variant_config(sim, "vtl")
