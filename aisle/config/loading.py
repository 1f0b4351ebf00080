"""Reading params.yaml: the YAML reader, ``key=value`` overrides, dotted keys applied to a tree."""

from __future__ import annotations

import copy
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from .fields import ParamError

__all__ = ["SECTIONS", "load_params", "apply_overrides", "parse_override", "yaml_value"]

#: The top-level sections of params.yaml.
SECTIONS = (
    "scenario",
    "channel",
    "energy",
    "noma",
    "metrics",
    "traversal",
    "learning",
    "planning",
    "experiments",
    "figures",
    "notebooks",
)


class _Loader(yaml.SafeLoader):
    """SafeLoader that also reads YAML 1.2 floats such as ``2.4e9`` (PyYAML's 1.1 rules want ``2.4e+9``)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def yaml_value(text: str) -> Any:
    """Read one value as YAML, as params.yaml would (``2.4e9`` is a number, ``[1, 2]`` a list,
    ``null`` None, anything else that parses a string)."""
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError:
        return text


def parse_override(item: str) -> tuple[str, Any]:
    """Split a ``key=value`` command-line override; the value is read by :func:`yaml_value`.

    Raises
    ------
    ParamError
        If there is no ``=`` or the key is empty (the message names the item).
    """
    key, sep, value = item.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ParamError(item, "an override must read key=value (e.g. scenario.slots=50)")
    return key, yaml_value(value.strip())


def apply_overrides(tree: Mapping, overrides: Mapping[str, Any] | None) -> dict:
    """A deep copy of ``tree`` with dotted-key overrides applied (each key must exist already)."""
    out = copy.deepcopy(dict(tree))
    for dotted, value in (overrides or {}).items():
        node = out
        *parents, leaf = str(dotted).split(".")
        for part in parents:
            if not isinstance(node.get(part), dict):
                raise ParamError(dotted, "unknown key (override)")
            node = node[part]
        if leaf not in node:
            raise ParamError(dotted, "unknown key (override)")
        node[leaf] = value
    return out


def load_params(path: str | Path, overrides: Mapping[str, Any] | None = None) -> dict:
    """Read a params file and apply dotted-key overrides; check its sections are known mappings.

    Parameters
    ----------
    path : str or Path
        YAML file.
    overrides : mapping, optional
        Dotted keys to values, e.g. ``{"scenario.p_max_dbm": 30}``. Each key must exist.

    Returns
    -------
    dict
        The raw parameter tree (dBm/dB units as in the file).
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ParamError(str(path), f"cannot read file ({exc.strerror})") from None
    try:
        raw = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        line = getattr(getattr(exc, "problem_mark", None), "line", None)
        where = f" at line {line + 1}" if line is not None else ""
        raise ParamError(str(path), f"not valid YAML{where}") from None
    if not isinstance(raw, dict):
        raise ParamError(str(path), "must be a mapping of sections")
    for section, body in raw.items():
        if section not in SECTIONS:
            raise ParamError(str(section), f"unknown section; known: {list(SECTIONS)}")
        if not isinstance(body, dict):
            raise ParamError(str(section), "must be a mapping")
    return apply_overrides(raw, overrides)
