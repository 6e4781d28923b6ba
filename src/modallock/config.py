"""Loading and validating ``config/config.yaml`` outside Snakemake (tests, notebooks).

Inside the workflow the Snakefile validates the same file with
``snakemake.utils.validate`` against the same schema; this module gives the package
and the tests one way to get an identical, validated dictionary.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

PROJECT_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_CONFIG = PROJECT_ROOT / "config" / "config.yaml"
SCHEMA = PROJECT_ROOT / "config" / "schema.yaml"


class ConfigError(ValueError):
    """A configuration value is missing, mistyped or out of range."""


def validate_config(config: dict[str, Any], schema_path: str | Path = SCHEMA) -> None:
    """Validate ``config`` against the JSON schema; raise :class:`ConfigError` naming the key.

    Parameters
    ----------
    config : dict
        The parsed configuration.
    schema_path : path
        The schema (``config/schema.yaml``).
    """
    import jsonschema

    schema = yaml.safe_load(Path(schema_path).read_text())
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for err in errors:
            key = ".".join(str(p) for p in err.absolute_path) or "<top level>"
            lines.append(f"  {key}: {err.message}")
        raise ConfigError(
            f"invalid configuration ({len(errors)} problem(s)); fix these keys in the config file:\n"
            + "\n".join(lines)
        )


def load_config(path: str | Path = DEFAULT_CONFIG, validate: bool = True) -> dict[str, Any]:
    """Read a config YAML file and (by default) validate it.

    Parameters
    ----------
    path : path
        Config file, default ``config/config.yaml`` of the project.
    validate : bool
        Validate against ``config/schema.yaml``.

    Returns
    -------
    dict
        The configuration.
    """
    path = Path(path)
    try:
        config = yaml.safe_load(path.read_text())
    except FileNotFoundError as exc:
        raise ConfigError(f"config file {path} does not exist") from exc
    except yaml.YAMLError as exc:
        raise ConfigError(f"config file {path} is not valid YAML: {exc}") from exc
    if not isinstance(config, dict):
        raise ConfigError(f"config file {path} must hold a mapping of keys to values")
    if validate:
        validate_config(config)
    return config
