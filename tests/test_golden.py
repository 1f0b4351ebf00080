"""Golden hashes (tests/golden.py): each deterministic workload gives, in the numeric mode, the
bits recorded in tests/golden.json, whichever x86-64 CPU runs it; a drift names the workload."""

from __future__ import annotations

import json

import pytest

from aisle.numeric import NAME, describe
from tests.golden import GOLDEN, WORKLOADS, compute

RECORDED = json.loads(GOLDEN.read_text())


def test_the_golden_file_covers_every_workload_in_this_mode():
    assert sorted(RECORDED["hashes"]) == sorted(WORKLOADS)
    assert RECORDED["mode"] == NAME, "the numeric mode changed: recompute with `python -m tests.golden --write`"


@pytest.mark.parametrize("name", sorted(WORKLOADS))
def test_a_workload_gives_its_recorded_bits(name):
    got = compute(name)
    assert got == RECORDED["hashes"][name], (
        f"workload {name!r} moved (recorded on {RECORDED['recorded_on']}; here: {describe()}); an intended "
        f"change of the numbers: `python -m tests.golden --write`"
    )
