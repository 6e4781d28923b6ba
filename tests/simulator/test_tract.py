"""The vocal tract: resonances of the discretised Webster operator and Crank–Nicolson energy."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from modallock.simulator.model import AREA_DIR, VowelModel, load_vowel
from modallock.simulator.tract import (
    AreaFunction,
    assemble,
    cn_step,
    crank_nicolson,
    energy,
    modal_crank_nicolson,
    modal_step,
    read_area_function,
    resonances,
    resonances_open,
)

C = 350.0
#: The cross-check table of /work/shared/area_functions/README.md (Hz).
README_TABLE = {
    "story1998_female_i.csv": (312, 2799, 3195),
    "story1998_female_A.csv": (815, 1668, 3089),
    "maeda_oe.csv": (522, 1517, 2397),
}


def uniform(length_m=0.17, area_m2=3e-4, n_sections=10):
    return AreaFunction("tube", np.full(n_sections, length_m / n_sections), np.full(n_sections, area_m2))


def test_uniform_tube_gives_quarter_wave_resonances():
    tube = uniform()
    f = resonances_open(assemble(tube, 100, C), 4)
    expected = (2 * np.arange(1, 5) - 1) * C / (4 * tube.length_m)
    np.testing.assert_allclose(f, expected, rtol=5e-3)
    # the damped problem with a near-zero lip resistance tends to the same values
    fd, bw = resonances(assemble(tube, 100, C), 1e-4, 2)
    np.testing.assert_allclose(fd, expected[:2], rtol=5e-3)
    assert np.all(bw < 1.0)


def test_an_open_glottis_raises_f1_towards_the_open_tubes():
    """Closed at the glottis a uniform tube resonates at c/4L; open at both ends (a glottal
    stiffness far above the tube's own, A/Δx) at c/2L; a glottal channel in between."""
    tube = uniform()
    fem = assemble(tube, 100, C)
    closed = resonances(fem, 1e-4, 1)[0][0]
    assert closed == pytest.approx(C / (4 * tube.length_m), rel=5e-3)
    assert resonances(fem, 1e-4, 1, glottal_stiffness_m=0.0)[0][0] == closed
    wide = resonances(fem, 1e-4, 1, glottal_stiffness_m=1e3 * tube.areas_m2[0] * 100 / tube.length_m)[0][0]
    assert wide == pytest.approx(C / (2 * tube.length_m), rel=1e-2)
    rising = [resonances(fem, 1e-4, 1, glottal_stiffness_m=s)[0][0] for s in (1e-4, 1e-3, 1e-2)]
    assert closed < rising[0] < rising[1] < rising[2] < wide


@pytest.mark.parametrize("name", sorted(README_TABLE))
def test_area_function_resonances_match_the_table(name):
    f = resonances_open(assemble(read_area_function(AREA_DIR / name), 100, C), 3)
    np.testing.assert_allclose(f, README_TABLE[name], rtol=1e-2)


def test_standin_is_scaled_to_the_papers_f1(config):
    model = VowelModel(config["simulator"], "oe")
    assert model.f1_hz == pytest.approx(647.0, rel=5e-3)
    f, bw = model.formants(1)
    # the configured θ (0.09: 59 Hz) keeps B1 inside the closed-glottis F1 bandwidths of
    # Fujimura & Lindqvist (1971), typically 35 Hz (semi-open) to 70 Hz (close vowels)
    assert 35 < bw[0] < 70


def test_packaged_area_functions_are_the_shared_ones(config):
    for vcfg in config["simulator"]["tract"]["vowels"].values():
        table = pd.read_csv(AREA_DIR / vcfg["file"])
        assert list(table.columns) == ["section", "distance_from_glottis_cm", "length_cm", "area_cm2"]
    assert (AREA_DIR / "SOURCES.md").is_file()


def test_crank_nicolson_conserves_energy_of_the_closed_lossless_tract(config):
    area = load_vowel(config["simulator"], "oe")
    fem = assemble(area, 100, C)
    dt = 2e-5
    cn = crank_nicolson(fem, np.inf, dt)  # θ → ∞: closed lips, C = 0
    rng = np.random.default_rng(1)
    psi = rng.normal(size=fem.n_nodes) * 1e-3
    pi = rng.normal(size=fem.n_nodes)
    work = np.empty_like(psi)
    e0 = energy(fem, psi, pi)
    for _ in range(20000):
        cn_step(
            psi,
            pi,
            0.0,
            0.0,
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
    assert abs(energy(fem, psi, pi) / e0 - 1) < 1e-10
    # with the lip resistance the same scheme dissipates
    cn_lossy = crank_nicolson(fem, 0.1, dt)
    for _ in range(2000):
        cn_step(
            psi,
            pi,
            0.0,
            0.0,
            cn_lossy.b_diag,
            cn_lossy.b_off,
            cn_lossy.k_diag,
            cn_lossy.k_off,
            cn_lossy.s_sub,
            cn_lossy.s_cprime,
            cn_lossy.s_inv,
            cn_lossy.s_low,
            dt,
            cn_lossy.c2,
            cn_lossy.source_gain,
            work,
        )
    assert energy(fem, psi, pi) < 0.9 * e0


def test_bad_area_table_names_file_and_row(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("section,distance_from_glottis_cm,length_cm,area_cm2\n1,0.5,1.0,2.0\n2,1.5,1.0,-1\n")
    with pytest.raises(ValueError, match=r"bad.csv, row 2: area_cm2"):
        read_area_function(bad)


def test_modal_crank_nicolson_is_the_same_map_as_the_tridiagonal_solve(config):
    """The loop's eigenbasis form of the tract step reproduces :func:`cn_step` to round-off."""
    model = VowelModel(config["simulator"], "oe")
    cn, mc = model.cn, model.modal
    n, dt = model.fem.n_nodes, model.dt
    assert mc.n_modes == n + 1  # 2(N + 1) real dimensions: no mode dropped
    # a glottal-pulse-like input: half-wave rectified 400 Hz with a DC part, 0.4 s
    t = dt * np.arange(20001)
    v = 20.0 * np.maximum(np.sin(2 * np.pi * 400 * t), 0.0) ** 2
    psi, pi, work = np.zeros(n), np.zeros(n), np.empty(n)
    y = mc.to_modal(psi, pi)
    ref, got = np.empty((len(t) - 1, 2)), np.empty((len(t) - 1, 2))
    for i in range(len(t) - 1):
        cn_step(
            psi,
            pi,
            v[i],
            v[i + 1],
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
        ref[i] = pi[0], pi[-1]
        got[i] = modal_step(y, v[i] + v[i + 1], mc.table)
    assert np.abs(ref).max() > 0
    assert np.abs(got - ref).max() < 1e-9 * np.abs(ref).max()
    psi_m, pi_m = mc.from_modal(y)
    np.testing.assert_allclose(pi_m, pi, rtol=0, atol=1e-9 * np.abs(pi).max())
    # Ψ itself only up to round-off of its (growing) mean: compare the deviations
    np.testing.assert_allclose(psi_m - psi_m.mean(), psi - psi.mean(), rtol=0, atol=1e-8 * np.abs(psi).max())


def test_modal_form_refuses_the_closed_lossless_tract(config):
    fem = assemble(load_vowel(config["simulator"], "oe"), 100, C)
    with pytest.raises(ValueError, match="not diagonalisable"):
        modal_crank_nicolson(crank_nicolson(fem, np.inf, 2e-5), fem.n_nodes)


def test_wall_loss_adds_its_bandwidth_at_the_modes_frequency_and_leaves_the_paper_tract_alone(config):
    """The free decay of F1 through the wall-damped modal map: its frequency is kept and its
    bandwidth grows by exactly σ(F1)/π = ½ (f_w/F1)² (r_w/m_w) / π; the paper variant's map
    (resistance_over_mass_s = 0) is the lossless-wall map, bit for bit."""
    from modallock.simulator.model import variant_config
    from modallock.simulator.tract import wall_decay_rate

    paper = VowelModel(config["simulator"], "i")
    inter = VowelModel(variant_config(config["simulator"], "interactive"), "i")
    plain = modal_crank_nicolson(paper.cn, paper.fem.n_nodes)
    assert np.array_equal(paper.modal.table, plain.table)
    f_w, rm = inter.wall["closed_tract_resonance_hz"], inter.wall["resistance_over_mass_s"]
    assert rm > 0
    lam0 = plain.table[0] + 1j * plain.table[1]
    lam1 = inter.modal.table[0] + 1j * inter.modal.table[1]
    k = int(np.argmin(np.where(plain.table[1] > 0, np.abs(np.angle(lam0)), np.inf)))  # F1's pair
    f1 = 2 / paper.dt * np.tan(0.5 * np.angle(lam0[k])) / (2 * np.pi)
    assert f1 == pytest.approx(paper.f1_hz, rel=1e-3)
    assert np.angle(lam1[k]) == pytest.approx(np.angle(lam0[k]), rel=1e-12)
    # decay rates from the eigenvalues' moduli over one step
    sigma = -(np.log(abs(lam1[k])) - np.log(abs(lam0[k]))) / paper.dt
    assert sigma == pytest.approx(0.5 * (f_w / f1) ** 2 * rm, rel=1e-9)
    assert float(wall_decay_rate(np.array([f1]), f_w, rm)[0]) == pytest.approx(sigma, rel=1e-9)
    # the reported bandwidth: lip loss plus the wall's σ/π (56 Hz for [i] with the configured walls)
    b_paper, b_inter = paper.formants(1)[1][0], inter.formants(1)[1][0]
    assert b_inter - b_paper == pytest.approx(sigma / np.pi, rel=1e-3)
    assert 50.0 < b_inter - b_paper < 62.0
