"""Result files keep wall-clock times apart (aisle/files.py)."""

from __future__ import annotations

import json

from aisle.files import read_record, timing_path, write_record


def test_a_record_is_written_without_its_wall_times_and_read_back_whole(tmp_path):
    record = {
        "total_ee": 1.5,
        "eval_wall_s": 0.25,
        "expert": {"pairs": 80, "generation_wall_s": 3.0, "path": None},
        "planning": {"starts": ["a"], "wall_s": 1.0},
        "walls": 2,  # a name that only contains "wall" is a result
    }
    path = tmp_path / "summary.json"
    write_record(path, record)
    stored = json.loads(path.read_text())
    assert stored == {"total_ee": 1.5, "expert": {"pairs": 80, "path": None}, "planning": {"starts": ["a"]}, "walls": 2}
    assert timing_path(path).name == "summary.timing.json"
    assert json.loads(timing_path(path).read_text()) == {
        "eval_wall_s": 0.25,
        "expert": {"generation_wall_s": 3.0},
        "planning": {"wall_s": 1.0},
    }
    assert read_record(path) == record
    first = path.read_bytes()
    write_record(path, {**record, "eval_wall_s": 9.0, "planning": {"starts": ["a"], "wall_s": 7.0}})
    assert path.read_bytes() == first  # another run's times: the same result bytes
    timing_path(path).unlink()  # a store restored from the DVC cache has no timing files
    assert read_record(path) == stored
    write_record(path, record)
    write_record(path, {"total_ee": 2.0})  # no times at all: no timing file, not the stale one
    assert not timing_path(path).exists() and read_record(path) == {"total_ee": 2.0}
