"""The VocalTractLab peer's functions: speaker selection, F1 peak, commands, f0 track, jumps, summary.

The tests of the pure functions use synthetic spectra, sounds and trajectories with known
answers; those that call VocalTractLab itself are skipped (with the reason) where the
optional extra ``peer`` is not installed.
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pandas as pd
import pytest

from modallock.peer_vtl import glides, session
from modallock.peer_vtl import jumps as peer_jumps
from modallock.simulator.jumps import JUMP_COLUMNS

needs_vtl = pytest.mark.skipif(
    importlib.util.find_spec("vocaltractlab_cython") is None,
    reason="VocalTractLab is not installed (optional extra: pip install -e '.[peer]')",
)

SPEAKER = """<speaker>
  <glottis_models>
    <glottis_model type="Geometric glottis" selected="1">
    </glottis_model>
    <glottis_model type="Two-mass model" selected="0">
    </glottis_model>
    <glottis_model type="Triangular glottis" selected="0">
    </glottis_model>
  </glottis_models>
</speaker>"""


def test_select_glottis_model_marks_exactly_the_named_model():
    out = session.select_glottis_model(SPEAKER, "Triangular glottis")
    assert out.count('selected="1"') == 1
    assert '<glottis_model type="Triangular glottis" selected="1">' in out
    assert '<glottis_model type="Geometric glottis" selected="0">' in out
    # nothing but the flags changes
    assert out.replace('selected="1"', "").replace('selected="0"', "") == SPEAKER.replace('selected="1"', "").replace(
        'selected="0"', ""
    )


def test_select_glottis_model_names_the_models_it_has():
    with pytest.raises(ValueError, match=r"JD3\.speaker: no glottis model 'Triangle'.*Two-mass model"):
        session.select_glottis_model(SPEAKER, "Triangle", "JD3.speaker")


def test_bad_runs_are_refused_naming_the_key_and_the_choices():
    xml = SPEAKER.replace(
        "<glottis_models>", '<shape name="a">\n</shape>\n<shape name="2">\n</shape>\n<glottis_models>'
    ).replace(
        '<glottis_model type="Triangular glottis" selected="0">',
        '<glottis_model type="Triangular glottis" selected="0">\n<shape name="modal">\n</shape>',
    )
    assert session.speaker_shapes(xml, "Triangular glottis") == (["a", "2"], ["modal"])
    cfg = {"speaker": "JD3", "glottis_model": "Triangular glottis", "glottis_shape": "modal"}
    run = {"tract_shape": "2", "f_low_hz": 150.0, "f_high_hz": 450.0, "duration_s": 2.5}
    session.check_run("r", run, cfg, xml)
    with pytest.raises(ValueError, match=r"simulator\.vtl\.runs\.r\.tract_shape: .* no tract shape 'i'; it has a, 2"):
        session.check_run("r", {**run, "tract_shape": "i"}, cfg, xml)
    with pytest.raises(ValueError, match=r"simulator\.vtl\.glottis_shape: .* no shape 'pressed'; it has modal"):
        session.check_run("r", run, {**cfg, "glottis_shape": "pressed"}, xml)
    with pytest.raises(ValueError, match=r"simulator\.vtl\.runs\.r: f_high_hz \(150\.0\) must be above"):
        session.check_run("r", {**run, "f_high_hz": 150.0}, cfg, xml)


def test_first_peak_is_the_lowest_resonance_to_a_fraction_of_a_bin():
    fs, n = 44100.0, 16384
    f = np.arange(n) * fs / n
    f = np.minimum(f, fs - f)  # symmetric spectrum, as VTL returns

    def spectrum(x):
        def resonance(fr, bw):
            return 1.0 / np.abs(1 - (x / fr) ** 2 + 1j * x * bw / fr**2)

        return resonance(318.3, 60.0) + 0.3 * resonance(1450.0, 90.0)

    mag = spectrum(f)
    # the true maxima of the magnitude (below the natural frequencies: 315.5 Hz for the first)
    fine = np.arange(100.0, 2000.0, 0.01)
    m = spectrum(fine)
    peaks = fine[1:-1][(m[1:-1] > m[:-2]) & (m[1:-1] > m[2:])]
    assert len(peaks) == 2 and peaks[0] == pytest.approx(315.5, abs=0.1)
    assert session.first_peak_hz(mag, fs, (100.0, 1500.0)) == pytest.approx(peaks[0], abs=0.2)  # bins are 2.7 Hz
    assert session.first_peak_hz(mag, fs, (600.0, 2000.0)) == pytest.approx(peaks[1], abs=0.5)
    with pytest.raises(ValueError, match="no resonance .* between 2000 and 3000 Hz"):
        session.first_peak_hz(mag, fs, (2000.0, 3000.0))


def test_glide_commands_go_up_and_back_down_linearly():
    rate = 44100 / 110
    c = glides.glide_commands(150.0, 450.0, 2.5, 0.3, rate)
    counts = c["phase"].value_counts()
    assert counts["settle"] == round(0.3 * rate) and counts["rise"] == round(2.5 * rate) + 1
    assert counts["fall"] == round(2.5 * rate)
    rise, fall = c[c["phase"] == "rise"], c[c["phase"] == "fall"]
    assert rise["f_tilde_hz"].iloc[0] == 150.0 and rise["f_tilde_hz"].iloc[-1] == 450.0
    assert fall["f_tilde_hz"].iloc[-1] == 150.0
    slope = np.diff(rise["f_tilde_hz"]) * rate
    assert np.allclose(slope, 300.0 / (round(2.5 * rate) / rate))  # 120 Hz/s
    assert np.allclose(np.diff(c["time_s"]), 1 / rate)
    assert (c.loc[c["phase"] == "settle", "f_tilde_hz"] == 150.0).all()
    with pytest.raises(ValueError, match="fewer than two VTL frames"):
        glides.glide_commands(150.0, 450.0, 0.001, 0.3, rate)


def _harmonic_sound(t, f0, sub_mask, fs):
    """Five harmonics of f0(t); where ``sub_mask``, a component at f0/2 as well (period doubling)."""
    phase = 2 * np.pi * np.cumsum(f0) / fs
    x = sum(np.sin(k * phase) / k for k in range(1, 6))
    # a component at f0/2 makes the period two cycles long
    x = x + np.where(sub_mask, 0.8, 0.0) * np.sin(0.5 * phase)
    return 0.5 * x / np.max(np.abs(x))


def test_f0_trajectory_tracks_the_oscillation_and_flags_subharmonic_frames(config):
    fs = 44100
    rate = fs / 110
    commands = glides.glide_commands(250.0, 400.0, 0.6, 0.1, rate)
    t = np.arange(int(commands["time_s"].iloc[-1] * fs)) / fs
    command = np.interp(t, commands["time_s"], commands["f_tilde_hz"])
    f0 = 0.9 * command  # a voice 10 % below its command
    sub = (t > 0.55) & (t < 0.65)  # around the top: period doubled
    audio = _harmonic_sound(t, f0, sub, fs)
    traj = glides.f0_trajectory(audio, fs, commands, "synth", "2", 317.5, config["simulator"]["vtl"]["pitch"], 0.6)
    assert list(traj.columns) == list(glides.TRAJECTORY_COLUMNS)
    assert set(traj["glide"]) == {"synth_rise", "synth_fall"}
    inside = (traj["run_time_s"] > 0.58) & (traj["run_time_s"] < 0.62)
    assert traj.loc[inside, "subharmonic"].all()  # Praat's period = two cycles there
    assert np.allclose(traj.loc[inside, "f0_praat_hz"], 0.45 * traj.loc[inside, "f_tilde_hz"], rtol=0.03)
    assert traj.loc[inside, "f0_hz"].isna().all()
    clean = (np.abs(traj["run_time_s"] - 0.6) > 0.07) & (traj["run_time_s"] > 0.15) & (traj["run_time_s"] < 1.25)
    ratio = traj.loc[clean, "f0_hz"] / traj.loc[clean, "f_tilde_hz"]
    assert ratio.notna().all() and np.allclose(ratio, 0.9, atol=0.01)
    assert not traj.loc[clean, "subharmonic"].any()
    # each glide's time starts at its own start; the fall begins after the rise
    for direction in ("rise", "fall"):
        start = commands.loc[commands["phase"] == direction, "time_s"].iloc[0]
        g = traj[traj["direction"] == direction]
        assert np.allclose(g["run_time_s"] - g["time_s"], start, atol=1e-9)
        assert g["run_time_s"].min() >= start - 1e-9


def _branch_run(step_hz=0.5, f1=320.0):
    """A hand-made run with known branches: the rise follows the command to 300 Hz, holds at F1
    up to a command of 430 Hz and jumps to it; the fall follows the command to 400 Hz and
    drops to F1, then follows F1 down to the command."""
    up = np.arange(200.0, 450.0 + step_hz / 2, step_hz)
    f_up = np.where(up < 300, up, np.where(up <= 430, f1, up))
    f_up = np.where((up > 300) & (up <= 430), f1 + 2.0 * np.sin(up), f_up)  # a wobble of ±2 Hz
    down = up[::-1][1:]
    f_down = np.where(down >= 400, down, np.minimum(f1, down))
    dt = 0.005  # 100 Hz/s at 0.5 Hz per frame
    rows = []
    for direction, cmd, f0 in (("rise", up, f_up), ("fall", down, f_down)):
        t = np.arange(len(cmd)) * dt
        rows.append(
            pd.DataFrame(
                {
                    "glide": f"synth_{direction}",
                    "run": "synth",
                    "vowel": "2",
                    "direction": direction,
                    "feedback": True,
                    "time_s": t,
                    "f_tilde_hz": cmd,
                    "f0_praat_hz": f0,
                    "subharmonic": False,
                    "f0_hz": f0,
                    "f1_hz": f1,
                }
            )
        )
    traj = pd.concat(rows, ignore_index=True)
    traj["run_time_s"] = np.arange(len(traj)) * dt
    return traj[list(glides.TRAJECTORY_COLUMNS)]


def test_jumps_and_summary_of_a_run_with_known_branches(config):
    traj = _branch_run()
    cfg = config["simulator"]["vtl"]
    rows = peer_jumps.jump_rows(traj, cfg["jumps"])
    jumps = peer_jumps.jumps_table(rows)
    assert (
        list(jumps.columns) == [*JUMP_COLUMNS, *(() if "source" in JUMP_COLUMNS else ("source",))]
        and (jumps["source"] == "vtl").all()
    )
    rise, fall = jumps.set_index("direction").loc["rise"], jumps.set_index("direction").loc["fall"]
    assert rise["n_jumps"] == 1 and rise["jump_from_hz"] == pytest.approx(320, abs=2.5)
    assert rise["jump_to_hz"] == pytest.approx(432, abs=3)
    # jump_from is read before the start of the merged detection, up to one window (0.15 s =
    # 30 frames = 15 Hz of command here) before the drop at 400 Hz
    assert fall["n_jumps"] == 1 and fall["jump_from_hz"] == pytest.approx(415.5, abs=1.5)
    assert fall["jump_to_hz"] == pytest.approx(320, abs=0.1)
    s = peer_jumps.run_summary(traj, jumps, cfg["lock_tolerance"])
    assert s["rise_switch_f_tilde_hz"] == pytest.approx(430.0)
    assert s["fall_switch_f_tilde_hz"] == pytest.approx(400.0)
    assert s["hysteresis_hz"] == pytest.approx(30.0)
    # the plateau: from where f0 came within 4 % of F1 (it steps from 299.5 Hz to F1 at a
    # command of 300 Hz) to the end of the lower branch
    assert s["plateau_f_tilde_low_hz"] == pytest.approx(300.0) and s["plateau_f_tilde_high_hz"] == pytest.approx(430.0)
    assert s["phi_u_hz"] == pytest.approx(130.0)
    # the fall: f0 = F1 from a command of 399.5 Hz down to F1, then f0 = command, within 4 % of
    # F1 down to 307.5 Hz (> 307.2 Hz)
    assert s["phi_d_hz"] == pytest.approx(399.5 - 307.5)
    assert 318.0 <= s["plateau_f0_min_hz"] < s["plateau_f0_max_hz"] <= 322.0
    assert s["plateau_f0_over_f1"] == pytest.approx(1.0, abs=0.005)
    assert s["rise_gap_low_hz"] == pytest.approx(s["plateau_f0_max_hz"]) and s["rise_gap_high_hz"] == pytest.approx(
        430.5
    )
    assert s["subharmonic_s"] == 0.0


def test_summary_of_a_run_without_jumps_is_nan_but_for_f1(config):
    traj = _branch_run()
    traj["f0_hz"] = traj["f_tilde_hz"] * 0.98
    jumps = peer_jumps.jumps_table(peer_jumps.jump_rows(traj, config["simulator"]["vtl"]["jumps"]))
    assert (jumps["n_jumps"] == 0).all()
    s = peer_jumps.run_summary(traj, jumps, 0.04)
    assert s["f1_hz"] == 320.0 and np.isnan(s["hysteresis_hz"]) and np.isnan(s["plateau_f0_min_hz"])


def test_the_vtl_jump_criterion_counts_a_branch_switch_not_a_step_while_following(config):
    """At 120 Hz/s, f0 that follows the command 25 Hz below it and then steps onto it (43 Hz
    within the 0.15 s window, like shape "a" near 2 f0 = F1) has no jump with the VTL criterion
    (60 Hz) -- it would with 40 Hz -- while the branch switches of :func:`_branch_run` do."""
    traj = _branch_run()
    cmd = traj["f_tilde_hz"].to_numpy()
    traj["time_s"] = traj["time_s"] * 100.0 / 120.0
    traj["f0_hz"] = np.where((cmd >= 320.0) & (cmd < 367.0), cmd - 25.0, cmd)
    cfg = config["simulator"]["vtl"]["jumps"]
    assert (peer_jumps.jumps_table(peer_jumps.jump_rows(traj, cfg))["n_jumps"] == 0).all()
    assert (peer_jumps.jumps_table(peer_jumps.jump_rows(traj, {**cfg, "jump_min_hz": 40.0}))["n_jumps"] == 1).all()
    switched = _branch_run()
    switched["time_s"] = switched["time_s"] * 100.0 / 120.0
    assert (peer_jumps.jumps_table(peer_jumps.jump_rows(switched, cfg))["n_jumps"] == 1).all()


def test_missing_vtl_says_how_to_install_it(monkeypatch):
    import builtins

    real_import = builtins.__import__

    def no_vtl(name, *args, **kwargs):
        if name.startswith("vocaltractlab_cython"):
            raise ImportError("No module named 'vocaltractlab_cython'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_vtl)
    with pytest.raises(ImportError, match=r"pip install -e '\.\[peer\]'"):
        session.vtl_api()


@needs_vtl
def test_vtl_speaker_has_the_triangular_glottis_and_the_reference_f1(config):
    cfg = config["simulator"]["vtl"]
    with session.VtlVoice(cfg["speaker"], cfg["glottis_model"]) as voice:
        # the triangular glottis's six control parameters (the geometric glottis has 11)
        assert voice.glottis_param_names() == ["F0", "PR", "XB", "XT", "AA", "AS"]
        assert voice.glottis("modal")[1] == pytest.approx(8000.0)  # lung pressure 800 Pa (in dPa)
        f1 = {
            s: voice.f1_hz(voice.tract(s), cfg["transfer_function_samples"], tuple(cfg["f1_search_hz"]))
            for s in ("2", "a")
        }
    assert f1["2"] == pytest.approx(318.0, abs=1.5) and f1["a"] == pytest.approx(668.0, abs=1.5)
    vtl, _ = session.vtl_api()
    assert vtl.get_constants()["n_glottis_params"] == 11  # the default speaker again after the block


@needs_vtl
def test_the_shipped_speaker_has_the_configured_shapes(config):
    cfg = config["simulator"]["vtl"]
    text = session.speaker_path(cfg["speaker"]).read_text()
    tract, glottis = session.speaker_shapes(text, cfg["glottis_model"])
    assert {"2", "a"} <= set(tract) and "modal" in glottis
    for run, run_cfg in cfg["runs"].items():
        session.check_run(run, run_cfg, cfg, text)
    with pytest.raises(FileNotFoundError, match="simulator.vtl.speaker: 'XY9' is neither"):
        session.speaker_path("XY9")


@needs_vtl
def test_vtl_synthesis_is_deterministic(config):
    cfg = config["simulator"]["vtl"]
    with session.VtlVoice(cfg["speaker"], cfg["glottis_model"]) as voice:
        c = glides.glide_commands(200.0, 260.0, 0.15, 0.0, voice.frame_rate_hz)
        tract = np.tile(voice.tract("2"), (len(c), 1))
        glottis = glides.glottis_frames(c, voice.glottis("modal"), voice.glottis_param_names())
        a, b = voice.synthesize(tract, glottis), voice.synthesize(tract, glottis)
    assert np.array_equal(a, b) and np.max(np.abs(a)) > 0.01
    assert np.allclose(glottis[:, 0], c["f_tilde_hz"]) and np.all(glottis[:, 1] == 8000.0)
