"""A bad configuration stops with a message naming the key (the schema, config/schema.yaml)."""

import pytest

from modallock.config import ConfigError, load_config, validate_config

from .conftest import deep_update


def test_out_of_range_and_mistyped_config_keys_are_named(config):
    with pytest.raises(ConfigError, match=r"stimuli\.glide\.constant_part_s: -0\.1 is less than the minimum"):
        validate_config(deep_update(config, {"stimuli": {"glide": {"constant_part_s": -0.1}}}))
    with pytest.raises(ConfigError, match=r"stimuli\.glide: Additional properties.*'ramps'"):
        validate_config(deep_update(config, {"stimuli": {"glide": {"ramps": 0.01}}}))
    with pytest.raises(ConfigError, match=r"trials\.block_size: 'x' is not of type 'integer'"):
        validate_config(deep_update(config, {"trials": {"block_size": "x"}}))


def test_missing_config_file(tmp_path):
    with pytest.raises(ConfigError, match="does not exist"):
        load_config(tmp_path / "nope.yaml")
