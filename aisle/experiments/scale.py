"""Beyond the paper's 3 users and 2 IRSs (issue 27): scenarios of N users and S IRSs, and the local
traversal's gap to the exhaustive one.

A scale scenario is the base scenario with N users drawn as the paper's are (uniform over the
area, from ``users_seed``) and the documented IRS sites of :data:`aisle.config.scenario.IRS_SITES`.
:func:`search_gap` runs the exhaustive traversal for some slots and, at every state it visits,
the local search (:func:`aisle.slot.traversal.coordinate_ascent`) from the same state: the slot EE
the local search keeps against the exhaustive best, and the associations each evaluated. Both
searches run on one record cache with the same warm starts, so a shared candidate is one solve and
the two see the same numbers for it.
"""

from __future__ import annotations

import numpy as np

from ..config import Scenario
from ..config.scenario import IRS_SITES
from ..learning.env import UavEnv

__all__ = ["scale_scenario", "search_gap"]


def scale_scenario(base: Scenario, n_users: int, n_irs: int, users_seed: int) -> Scenario:
    """``base`` with ``n_users`` users uniform over the area (from ``users_seed``, as
    :meth:`aisle.config.Scenario.from_dict` draws them) and the ``n_irs`` documented IRS sites."""
    if n_irs not in IRS_SITES:
        raise ValueError(f"n_irs: documented sites exist for S in {sorted(IRS_SITES)} (got {n_irs!r})")
    area = np.asarray(base.area_m, dtype=float)
    xy = np.random.default_rng(users_seed).uniform(0.0, 1.0, size=(n_users, 2)) * area
    return base.replace(users_xyz=np.column_stack([xy, np.zeros(n_users)]), irs_xyz=np.array(IRS_SITES[n_irs]))


def search_gap(scenario: Scenario, slots: int, warm_start: bool = True) -> dict:
    """The local search against the exhaustive one along the exhaustive trajectory.

    Parameters
    ----------
    scenario : Scenario
        Its ``traversal_search`` is ignored: both searches run.
    slots : int
        Slots of the exhaustive episode from ``scenario.start_xyz``.
    warm_start : bool
        ``learning.warm_start`` of both.

    Returns
    -------
    dict
        ``gap`` (slots,): 1 - EE(local) / EE(exhaustive) at each state (>= 0 up to the tie band);
        ``same`` (slots,): whether both kept the same association; ``local_evaluated``,
        ``exhaustive_evaluated`` (slots,): associations each search evaluated.
    """
    sc = scenario.replace(slots=int(slots))
    full = UavEnv(sc.replace(traversal_search="exhaustive"), warm_start=warm_start)
    local = UavEnv(sc.replace(traversal_search="local"), warm_start=warm_start, cache=full.cache)
    full.reset()
    gap, same, n_local, n_full = [], [], [], []
    for _ in range(sc.slots):
        local.set_state(**full.state())
        c_full, c_local = full.candidates_evaluated, local.candidates_evaluated
        a_full, a_local = full.expert_action(), local.expert_action()
        ee_full = full.records_of([a_full])[0].ee
        ee_local = local.records_of([a_local])[0].ee
        gap.append(1.0 - ee_local / ee_full)
        same.append(a_full == a_local)
        n_full.append(full.candidates_evaluated - c_full)
        n_local.append(local.candidates_evaluated - c_local)
        full.step(a_full)
    return {
        "gap": np.array(gap),
        "same": np.array(same),
        "local_evaluated": np.array(n_local),
        "exhaustive_evaluated": np.array(n_full),
    }
