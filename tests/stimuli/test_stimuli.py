"""Reference glides and cues, measured from the WAV files they are written to."""

import numpy as np
import pytest
import soundfile as sf

from modallock.stimuli.sounds import (
    MANIFEST_COLUMNS,
    GlideSpec,
    cue,
    n_samples,
    reference_glide,
    write_stimulus_set,
    zero_crossing_frequency,
)


def measured_frequency(x, fs):
    return zero_crossing_frequency(x, fs)


def test_zero_crossing_frequency_of_a_known_tone():
    fs = 16000
    t = np.arange(fs) / fs
    _, f = zero_crossing_frequency(np.sin(2 * np.pi * 237.3 * t + 0.3), fs)
    assert np.allclose(f, 237.3, rtol=1e-4)


@pytest.fixture(scope="module")
def stimulus_set(tmp_path_factory, config):
    root = tmp_path_factory.mktemp("stimuli")
    manifest = write_stimulus_set(config["stimuli"], root)
    return root, manifest


@pytest.mark.parametrize("direction", ["rise", "fall"])
@pytest.mark.parametrize("speed", ["fast", "slow"])
def test_glide_frequency_follows_formula_within_0p3_percent(stimulus_set, config, direction, speed):
    root, _ = stimulus_set
    x, fs = sf.read(root / f"glides/glide_{direction}_{speed}.wav")
    spec = GlideSpec.from_config(config["stimuli"], direction, speed)
    t_mid, f_measured = measured_frequency(x, fs)
    relative_error = np.abs(f_measured / spec.f0_hz(t_mid) - 1.0)
    assert relative_error.max() < 0.003
    # the whole glide is covered, from the first to the last period
    assert t_mid[0] <= 2.0 / spec.onset_hz and t_mid[-1] >= spec.total_s - 2.0 / spec.offset_hz


@pytest.mark.parametrize("direction", ["rise", "fall"])
def test_constant_parts_last_a_quarter_second(stimulus_set, config, direction):
    root, _ = stimulus_set
    x, fs = sf.read(root / f"glides/glide_{direction}_fast.wav")
    spec = GlideSpec.from_config(config["stimuli"], direction, "fast")
    t_mid, f = measured_frequency(x, fs)
    head = t_mid < spec.constant_part_s - 1.0 / spec.onset_hz
    tail = t_mid > spec.total_s - spec.constant_part_s + 1.0 / spec.offset_hz
    assert np.allclose(f[head], spec.onset_hz, rtol=1e-3)
    assert np.allclose(f[tail], spec.offset_hz, rtol=1e-3)
    # 20 ms into the glide the pitch has moved by more than the tolerance: the constant part ends at 0.25 s
    moving = (t_mid > spec.constant_part_s + 0.02) & (t_mid < spec.total_s - spec.constant_part_s - 0.02)
    assert np.all(np.abs(f[moving] / spec.onset_hz - 1) > 0.005)


def test_durations_exact_to_the_sample(stimulus_set, config):
    root, manifest = stimulus_set
    fs = config["stimuli"]["sample_rate_hz"]
    for row in manifest.itertuples():
        info = sf.info(root / row.file)
        assert info.samplerate == fs
        if row.kind == "glide":
            spec = GlideSpec.from_config(config["stimuli"], row.direction, row.speed)
            assert info.frames == round((0.5 + config["stimuli"]["glide"]["duration_s"][row.speed]) * fs)
            assert info.frames == n_samples(spec.total_s, fs)
        else:
            assert info.frames == round(3.5 * fs)  # 0.5 s vowel + 3 x (0.25 s beep + 0.75 s silence)


def test_manifest_columns_and_rows(stimulus_set):
    _, manifest = stimulus_set
    assert tuple(manifest.columns) == MANIFEST_COLUMNS
    assert sorted(manifest["kind"]) == ["cue"] * 4 + ["glide"] * 4
    glides = manifest[manifest.kind == "glide"]
    assert glides["vowel"].isna().all()
    assert set(zip(glides.direction, glides.speed)) == {(d, s) for d in ("rise", "fall") for s in ("fast", "slow")}
    rise = glides[glides.direction == "rise"]
    assert (rise.onset_hz == 200).all() and (rise.offset_hz == 400).all()
    cues = manifest[manifest.kind == "cue"]
    assert cues["speed"].isna().all() and cues["offset_hz"].isna().all()
    assert dict(zip(cues.direction, cues.onset_hz)) == {"rise": 200.0, "fall": 400.0}


@pytest.mark.parametrize("direction, pitch", [("rise", 200.0), ("fall", 400.0)])
def test_cue_beeps_at_onset_pitch_then_silence(config, direction, pitch):
    c = config["stimuli"]["cue"]
    fs = config["stimuli"]["sample_rate_hz"]
    x = cue("i", direction, config["stimuli"])
    for k in range(c["n_beeps"]):
        start = n_samples(c["vowel_s"] + k * (c["beep_s"] + c["beep_silence_s"]), fs)
        tone = x[start : start + n_samples(c["beep_s"], fs)]
        _, f = measured_frequency(tone, fs)
        assert np.allclose(f, pitch, rtol=1e-3)
        silence = x[start + n_samples(c["beep_s"], fs) : start + n_samples(c["beep_s"] + c["beep_silence_s"], fs)]
        assert np.all(silence == 0)


def test_synthetic_cue_vowels_differ_in_first_formant(config):
    """[ɑ] has more energy near its F1 (850 Hz) than [i] (F1 310 Hz), and vice versa."""
    fs = config["stimuli"]["sample_rate_hz"]
    spectra = {}
    for vowel in ("a", "i"):
        x = cue(vowel, "rise", config["stimuli"])[: n_samples(0.5, fs)]
        spectrum = np.abs(np.fft.rfft(x * np.hanning(len(x)))) ** 2
        freqs = np.fft.rfftfreq(len(x), 1 / fs)
        spectra[vowel] = lambda lo, hi, s=spectrum, f=freqs: s[(f >= lo) & (f < hi)].sum()
    ratio_a = spectra["a"](700, 1000) / spectra["a"](250, 400)
    ratio_i = spectra["i"](700, 1000) / spectra["i"](250, 400)
    assert ratio_a > 4 * ratio_i


def test_configured_vowel_wav_is_used(tmp_path, config):
    fs_in = 22050
    t = np.arange(fs_in) / fs_in
    sf.write(tmp_path / "a.wav", 0.3 * np.sin(2 * np.pi * 250 * t), fs_in)
    stim = {**config["stimuli"], "cue": {**config["stimuli"]["cue"], "vowel_wav": {"a": "a.wav", "i": None}}}
    fs = stim["sample_rate_hz"]
    x = cue("a", "rise", stim, project_dir=tmp_path)[: n_samples(0.5, fs)]
    _, f = measured_frequency(x[n_samples(0.05, fs) : n_samples(0.45, fs)], fs)
    assert np.allclose(f, 250.0, rtol=2e-3)


def test_unreadable_vowel_wav_names_file_and_key(tmp_path, config):
    (tmp_path / "broken.wav").write_bytes(b"not a wav")
    stim = {**config["stimuli"], "cue": {**config["stimuli"]["cue"], "vowel_wav": {"a": "broken.wav", "i": None}}}
    with pytest.raises(ValueError, match=r"broken\.wav.*stimuli\.cue\.vowel_wav\.a"):
        cue("a", "rise", stim, project_dir=tmp_path)


def test_glide_is_phase_continuous_and_ramped_only_at_the_ends(config):
    spec = GlideSpec.from_config(config["stimuli"], "rise", "fast")
    fs, amp = 44100, 0.5
    x = reference_glide(spec, fs, amp, ramp_s=0.01)
    # largest sample-to-sample step of a triangle at <= 400 Hz: slope 4*amp*f/fs; a phase jump would exceed it
    assert np.abs(np.diff(x)).max() <= 4 * amp * 400 / fs * 1.01
    ramp = n_samples(0.01, fs)
    assert abs(x[0]) < 1e-3 and abs(x[-1]) < 1e-3
    assert np.abs(x[ramp:-ramp]).max() == pytest.approx(amp, rel=1e-3)
