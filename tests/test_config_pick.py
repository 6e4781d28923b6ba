"""``modallock.config.pick``: exactly the named keys of the config, for a rule's narrow params."""

import copy

import pytest

from modallock.config import pick

CONFIG = {
    "seed": 7,
    "stimuli": {"sample_rate_hz": 44100, "glide": {"f_low_hz": 200.0, "f_high_hz": 400.0}, "cue": {"n_beeps": 3}},
    "analysis": {"pitch": {"pitch_floor_hz": 200.0, "pitch_ceiling_hz": 400.0}, "window": {"margin_after_s": 0.25}},
}


def test_named_leaves_and_sections_only_nested_as_in_the_config():
    got = pick(CONFIG, "analysis.pitch", "stimuli.glide.f_low_hz", "seed")
    assert got == {
        "analysis": {"pitch": {"pitch_floor_hz": 200.0, "pitch_ceiling_hz": 400.0}},
        "stimuli": {"glide": {"f_low_hz": 200.0}},
        "seed": 7,
    }


def test_under_returns_the_section_narrowed():
    assert pick(CONFIG, "glide.f_high_hz", "sample_rate_hz", under="stimuli") == {
        "glide": {"f_high_hz": 400.0},
        "sample_rate_hz": 44100,
    }
    assert pick(CONFIG, "pitch_floor_hz", under="analysis.pitch") == {"pitch_floor_hz": 200.0}


def test_the_config_is_never_changed_even_when_a_key_lies_inside_a_section_named_whole():
    before = copy.deepcopy(CONFIG)
    for keys in (("stimuli.glide", "stimuli.glide.f_low_hz"), ("stimuli.glide.f_low_hz", "stimuli.glide")):
        got = pick(CONFIG, *keys)
        assert got == {"stimuli": {"glide": {"f_low_hz": 200.0, "f_high_hz": 400.0}}}
        got["stimuli"]["extra"] = 1
    assert CONFIG == before


@pytest.mark.parametrize(
    "key, missing, where",
    [
        ("analysis.pitch.floor_hz", "'floor_hz'", "analysis.pitch"),
        ("stats.min_subjects", "'stats'", "the top level"),
        ("seed.value", "'value'", "seed"),
    ],
)
def test_a_missing_key_is_named_with_its_section_and_the_file(key, missing, where):
    with pytest.raises(KeyError) as exc:
        pick(CONFIG, key, source="wf/config/config.yaml")
    text = str(exc.value)
    assert repr(key) in text and f"no {missing} in {where}" in text and "wf/config/config.yaml" in text
