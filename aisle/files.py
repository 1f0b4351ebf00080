"""How result files are written: atomically, JSON in one form, wall-clock times apart.

Every result file is written by a process in the numeric mode (:mod:`aisle.numeric`), or not at
all. Wall-clock times are measurements of the machine, not results. :func:`write_record` writes a JSON
record without them and puts them in the record's timing file (``summary.json`` ->
``summary.timing.json``, :func:`timing_path`), so a rerun writes every result file byte for byte
the same, and ``.dvcignore`` (``*.timing.json``) keeps the timing files out of every DVC hash.
:func:`read_record` puts them back where they are still at hand.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from .numeric import require

__all__ = [
    "TIMING_SUFFIX",
    "write_text",
    "write_json",
    "is_timing",
    "split_timings",
    "timing_path",
    "read_timings",
    "write_timings",
    "write_record",
    "read_record",
]

#: A result file's timings are in the file of its name with this suffix.
TIMING_SUFFIX = ".timing.json"


def write_text(path: str | Path, text: str) -> None:
    """Write a file atomically (temporary file renamed into place); refused outside the numeric
    mode (:func:`aisle.numeric.require`), before anything is written."""
    path = Path(path)
    require(str(path))
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def write_json(path: str | Path, obj) -> None:
    write_text(path, json.dumps(obj, indent=2, sort_keys=True, default=_json_default) + "\n")


def _json_default(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.floating,)):
        return float(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def is_timing(key: str) -> bool:
    """Whether a record's key holds a wall-clock time (every such key ends in ``wall_s``)."""
    return key.endswith("wall_s")


def split_timings(record: dict) -> tuple[dict, dict]:
    """``record`` (nested dicts) without its timing keys (:func:`is_timing`), and those keys alone,
    nested as they were."""
    results, timings = {}, {}
    for key, value in record.items():
        if is_timing(key):
            timings[key] = value
        elif isinstance(value, dict):
            results[key], sub = split_timings(value)
            if sub:
                timings[key] = sub
        else:
            results[key] = value
    return results, timings


def _merge(results: dict, timings: dict) -> dict:
    out = dict(results)
    for key, value in timings.items():
        out[key] = _merge(out.get(key, {}), value) if isinstance(value, dict) else value
    return out


def timing_path(path: str | Path) -> Path:
    """The timing file of the result file ``path``: ``summary.json`` -> ``summary.timing.json``."""
    return Path(path).with_suffix(TIMING_SUFFIX)


def read_timings(path: str | Path) -> dict:
    """The timings recorded for the result file ``path`` (empty if none)."""
    tp = timing_path(path)
    return json.loads(tp.read_text()) if tp.is_file() else {}


def write_timings(path: str | Path, timings: dict) -> None:
    """Record ``timings`` (wall times, and how the file was computed: workers) for the result file
    ``path``, in its timing file."""
    if timings:
        write_json(timing_path(path), timings)
    else:
        timing_path(path).unlink(missing_ok=True)


def write_record(path: str | Path, record: dict) -> None:
    """Write a JSON record without its wall-clock times; those go to its timing file."""
    path = Path(path)
    results, timings = split_timings(record)
    write_json(path, results)
    write_timings(path, timings)


def read_record(path: str | Path) -> dict:
    """A record written by :func:`write_record`, with its timings where they are still at hand (a
    store restored from the DVC cache has none: its timing keys are then absent)."""
    path = Path(path)
    return _merge(json.loads(path.read_text()), read_timings(path))
