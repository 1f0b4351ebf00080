"""Beyond the paper's 3 users and 2 IRSs (issue 27): scenarios of N users and S IRSs, the local
traversal's gap to the exhaustive one, and the scale figure's tables.

A scale scenario is the base scenario with N users drawn as the paper's are (uniform over the
area, from ``users_seed``) and the documented IRS sites of :data:`aisle.config.scenario.IRS_SITES`.
:func:`search_gap` runs the exhaustive traversal for some slots and, at every state it visits,
the local search (:func:`aisle.slot.traversal.coordinate_ascent`) from the same state: the slot EE
the local search keeps against the exhaustive best, and the associations each evaluated. Both
searches run on one record cache with the same warm starts, so a shared candidate is one solve and
the two see the same numbers for it.

The scale figure (``figures.scale``, ``notebooks/scale.py``) draws the scale study's run store
(:func:`scale_data`: every scheme's total EE and its ratio to the upper bound's at each size and
layout) beside two tables the notebook computes from the model, as deterministic counts so that a
rerun writes the same bytes (wall times are in ``benchmarks/``): :func:`gap_table`, the local
search's gap to the exhaustive one over :data:`GAP_SLOTS` slots wherever S^N is at most
:data:`GAP_MAX_ASSOCIATIONS`, and :func:`cost_table`, the associations evaluated and the P2 / P3
subproblems solved per expert slot over :data:`COST_SLOTS` slots, with each training's slot
evaluations (its expert set's and its episodes'). :func:`fit_growth` fits their growth in N·S.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis.style import short_label
from ..config import SCHEMES, Scenario
from ..config.scenario import IRS_SITES
from ..learning.env import UavEnv
from ..slot.traversal import search_kind
from .figures import Committed, load_index
from .points import SCALE, experiments_config, load, resolve, scale_points

__all__ = [
    "scale_scenario",
    "search_gap",
    "slot_cost",
    "scale_data",
    "cell_configs",
    "gap_table",
    "cost_table",
    "fit_growth",
    "growth_table",
    "scale_claims",
    "scale_tables",
    "scale_metrics",
    "GAP_MAX_ASSOCIATIONS",
    "GAP_SLOTS",
    "COST_SLOTS",
    "WITHIN",
]

#: S^N up to which the figure runs the exhaustive traversal beside the local one (issue 27: 729)
GAP_MAX_ASSOCIATIONS = 729
#: slots of the exhaustive episode along which the gap is measured, per layout
GAP_SLOTS = 5
#: slots of the expert episode whose cost is counted, per layout
COST_SLOTS = 5
#: the claims' tolerance: AISLE holds when its total EE is at least 1 - WITHIN of the upper bound's
#: (fixed before the paper-size run)
WITHIN = 0.10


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
        ``exhaustive_ee``, ``local_ee`` (slots,): the two slot EEs (bit/J/Hz);
        ``same`` (slots,): whether both kept the same association; ``local_evaluated``,
        ``exhaustive_evaluated`` (slots,): associations each search evaluated.
    """
    sc = scenario.replace(slots=int(slots))
    full = UavEnv(sc.replace(traversal_search="exhaustive"), warm_start=warm_start)
    local = UavEnv(sc.replace(traversal_search="local"), warm_start=warm_start, cache=full.cache)
    full.reset()
    gap, same, n_local, n_full, ees = [], [], [], [], []
    for _ in range(sc.slots):
        local.set_state(**full.state())
        c_full, c_local = full.candidates_evaluated, local.candidates_evaluated
        a_full, a_local = full.expert_action(), local.expert_action()
        ee_full = full.records_of([a_full])[0].ee
        ee_local = local.records_of([a_local])[0].ee
        gap.append(1.0 - ee_local / ee_full)
        ees.append((ee_full, ee_local))
        same.append(a_full == a_local)
        n_full.append(full.candidates_evaluated - c_full)
        n_local.append(local.candidates_evaluated - c_local)
        full.step(a_full)
    return {
        "gap": np.array(gap),
        "exhaustive_ee": np.array([e[0] for e in ees]),
        "local_ee": np.array([e[1] for e in ees]),
        "same": np.array(same),
        "local_evaluated": np.array(n_local),
        "exhaustive_evaluated": np.array(n_full),
    }


def slot_cost(scenario: Scenario, slots: int, warm_start: bool = True) -> dict:
    """What the expert's slots cost, as counts: the traversal (``scenario.traversal_search``) from
    ``scenario.start_xyz`` for ``slots`` slots.

    Returns
    -------
    dict
        Per slot (arrays of shape (slots,)): ``evaluated``, the associations the traversal
        evaluated; ``solved``, those it solved (not found in the slot memo); ``p2_solves``,
        ``p3_solves``, the convex subproblems of those solves.
    """
    env = UavEnv(scenario.replace(slots=int(slots)), warm_start=warm_start)
    env.reset()
    out = {k: [] for k in ("evaluated", "solved", "p2_solves", "p3_solves")}
    for _ in range(int(slots)):
        before, n_before = set(env.cache), env.candidates_evaluated
        action = env.expert_action()
        new = [rec for key, rec in env.cache.items() if key not in before]
        out["evaluated"].append(env.candidates_evaluated - n_before)
        out["solved"].append(len(new))
        out["p2_solves"].append(sum(r.p2_solves for r in new))
        out["p3_solves"].append(sum(r.p3_solves for r in new))
        env.step(action)
    return {k: np.array(v, dtype=int) for k, v in out.items()}


#: the scale table's columns, in order
_COLUMNS = [
    "reading",
    "figure",
    "scheme",
    "n_users",
    "n_irs",
    "users_seed",
    "seed",
    "ns",
    "size_label",
    "total_ee",
    "avg_effective_throughput",
    "vs_upper_bound",
    "slots",
    "training_episodes",
    "solver_failures",
    "constraint_violations",
]


def _size_label(n: int, s: int) -> str:
    return f"N={n}, S={s}"


def scale_data(runs_dir: str | Path | Committed, reading: str | None = None) -> pd.DataFrame:
    """Every scheme's total EE at every size [N, S] and layout (users seed) of the scale study's
    store, and its ratio to the upper bound's at the same size and layout (``vs_upper_bound``).

    Returns
    -------
    DataFrame
        One row per run, the columns of ``_COLUMNS`` (``ns`` = N·S), ordered by N, S, users seed,
        then the schemes in the store's order (``figures.scale``'s), then the seed.
    """
    if isinstance(runs_dir, Committed):
        return runs_dir.table("scale", reading)[_COLUMNS]
    df = load_index(runs_dir, reading)
    df = df[df.figure == SCALE].copy()
    df["n_users"] = [int(x[0]) for x in df.x]
    df["n_irs"] = [int(x[1]) for x in df.x]
    df["users_seed"] = [int(x[2]) for x in df.x]
    df["ns"] = df.n_users * df.n_irs
    df["size_label"] = [_size_label(n, s) for n, s in zip(df.n_users, df.n_irs, strict=True)]
    cell = ["n_users", "n_irs", "users_seed"]
    bound = df[df.scheme == "upper_bound"].groupby(cell).total_ee.mean()
    df["vs_upper_bound"] = df.total_ee.values / bound.reindex(pd.MultiIndex.from_frame(df[cell])).values
    order = {s: k for k, s in enumerate(dict.fromkeys(df.scheme))}
    df["_order"] = df.scheme.map(order)
    df = df.sort_values([*cell, "_order", "seed"], kind="stable")
    return df[_COLUMNS].reset_index(drop=True)


def cell_configs(params_path: str | Path, profile: str, reading: str) -> dict:
    """Each scale cell (N, S, users seed) of ``profile`` under ``reading``: a resolved point
    (:class:`aisle.experiments.points.Resolved`) of its first trained scheme (its scenario every
    scheme of the cell shares; its learning values with that scheme's ``learning.tuned``), or of
    its first scheme where none is trained."""
    raw = load(params_path)
    schemes = experiments_config(raw).scale.schemes
    first = next((s for s in schemes if SCHEMES[s].trained), schemes[0])
    out = {}
    for p in scale_points(raw, profile):
        if p.reading == reading and p.scheme == first and tuple(p.x) not in out:
            out[tuple(p.x)] = resolve(raw, profile, p)
    return out


def _cell_key(n: int, s: int, u: int) -> dict:
    """The columns that name a cell in the gap and cost tables: its size, layout, N·S and S^N."""
    return {"n_users": n, "n_irs": s, "users_seed": u, "ns": n * s, "associations": s**n}


#: the gap table's columns (an empty table keeps them, so that its CSV reads back)
GAP_COLUMNS = [
    "n_users",
    "n_irs",
    "users_seed",
    "ns",
    "associations",
    "slot",
    "exhaustive_ee",
    "local_ee",
    "gap",
    "same",
    "local_evaluated",
    "exhaustive_evaluated",
]


def gap_table(cells: dict, slots: int = GAP_SLOTS, max_associations: int = GAP_MAX_ASSOCIATIONS) -> pd.DataFrame:
    """The local search's gap to the exhaustive one (:func:`search_gap`) along the exhaustive
    episode's first ``slots`` slots, in every cell of ``cells`` (:func:`cell_configs`) whose S^N
    is at most ``max_associations``: one row per cell and slot (``gap``: 1 - EE(local) /
    EE(exhaustive); ``same``: the same association kept; the associations each evaluated)."""
    rows = []
    for (n, s, u), r in cells.items():
        if s**n > max_associations:
            continue
        g = search_gap(r.scenario, slots, warm_start=r.lcfg.warm_start)
        for t in range(slots):
            rows.append(
                {
                    **_cell_key(n, s, u),
                    "slot": t,
                    "exhaustive_ee": float(g["exhaustive_ee"][t]),
                    "local_ee": float(g["local_ee"][t]),
                    "gap": float(g["gap"][t]),
                    "same": bool(g["same"][t]),
                    "local_evaluated": int(g["local_evaluated"][t]),
                    "exhaustive_evaluated": int(g["exhaustive_evaluated"][t]),
                }
            )
    return pd.DataFrame(rows, columns=GAP_COLUMNS)


def cost_table(cells: dict, slots: int = COST_SLOTS) -> pd.DataFrame:
    """What a cell costs, as counts, per layout: the expert's associations evaluated, solved, and
    P2 / P3 subproblems per slot (means over the first ``slots`` slots of its traversal,
    :func:`slot_cost`, with the scenario's own search), and each training's slot evaluations,
    ``expert_pairs`` expert slots at that mean plus ``episodes`` x ``train_slots`` steps of one
    slot each (``training_slot_evaluations``; memo hits count, the expert set is shared by every
    training of the cell; ``learning.episodes`` is the count, ``settle_window`` being null in the
    figures), and of those the expert set's alone (``expert_slot_evaluations``). The learning
    values are those of the cell's first trained scheme (its ``learning.tuned``)."""
    rows = []
    for (n, s, u), r in cells.items():
        c = slot_cost(r.scenario, slots, warm_start=r.lcfg.warm_start)
        per_slot = float(np.mean(c["evaluated"]))
        train_slots = r.lcfg.train_scenario(r.scenario).slots
        rows.append(
            {
                **_cell_key(n, s, u),
                "search": search_kind(r.scenario),
                "evaluated_per_slot": per_slot,
                "solved_per_slot": float(np.mean(c["solved"])),
                "p2_solves_per_slot": float(np.mean(c["p2_solves"])),
                "p3_solves_per_slot": float(np.mean(c["p3_solves"])),
                "expert_pairs": int(r.lcfg.expert_pairs),
                "expert_slot_evaluations": r.lcfg.expert_pairs * per_slot,
                "training_slot_evaluations": r.lcfg.expert_pairs * per_slot + r.lcfg.episodes * train_slots,
            }
        )
    return pd.DataFrame(rows)


def fit_growth(x, y) -> dict | None:
    """y ≈ a · x^b by least squares on log y against log x: ``{"a", "b"}`` to 6 significant
    digits (so that a rerun writes the same text), None with fewer than 3 distinct x or a y <= 0."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if len(np.unique(x)) < 3 or np.any(y <= 0) or np.any(x <= 0):
        return None
    lx, ly = np.log(x), np.log(y)
    b = float(np.sum((lx - lx.mean()) * (ly - ly.mean())) / np.sum((lx - lx.mean()) ** 2))
    a = float(math.exp(ly.mean() - b * lx.mean()))
    return {"a": float(f"{a:.6g}"), "b": float(f"{b:.6g}")}


#: the cost columns whose growth in N·S the figure fits (per-slot counts, and the expert set's: the
#: training's total, a sum with the episodes' fixed steps, is drawn, not fitted)
GROWTH = (
    "evaluated_per_slot",
    "solved_per_slot",
    "p2_solves_per_slot",
    "p3_solves_per_slot",
    "expert_slot_evaluations",
)


def growth_table(cost: pd.DataFrame, searches=("local",)) -> pd.DataFrame:
    """The fitted growth a · (N·S)^b of each cost column over the cells of each search kind
    (the layouts' means per size): one row per search and column (``a``, ``b`` NaN where fewer
    than 3 sizes ran it)."""
    rows = []
    for search in searches:
        c = cost[cost.search == search].groupby(["n_users", "n_irs"], sort=True)[["ns", *GROWTH]].mean()
        for col in GROWTH:
            fit = fit_growth(c.ns, c[col]) if len(c) else None
            rows.append(
                {
                    "search": search,
                    "cost": col,
                    "sizes": len(c),
                    "a": np.nan if fit is None else fit["a"],
                    "b": np.nan if fit is None else fit["b"],
                }
            )
    return pd.DataFrame(rows)


def scale_claims(df: pd.DataFrame, scheme: str = "aisle", within: float = WITHIN) -> pd.DataFrame:
    """At each size, the layouts in which ``scheme``'s total EE (its seeds' mean) is at least
    1 - ``within`` of the upper bound's (a one-sided test, as fixed before the run: a scheme may
    beat the per-slot bound, docs/model.md), and its ratio's worst, median and best over the
    layouts: one row per size."""
    rows = []
    d = df[df.scheme == scheme]
    if d.empty:
        return pd.DataFrame(columns=["claim", "n_users", "n_irs", "holds", "layouts", "worst", "median", "best"])
    per = d.groupby(["n_users", "n_irs", "users_seed"], sort=True).vs_upper_bound.mean()
    for (n, s), g in per.groupby(level=["n_users", "n_irs"], sort=True):
        rows.append(
            {
                "claim": f"{short_label(scheme)} at least {100 * (1 - within):.0f} % of the upper bound "
                f"at N = {n}, S = {s}",
                "n_users": int(n),
                "n_irs": int(s),
                "holds": int((g >= 1.0 - within).sum()),
                "layouts": int(len(g)),
                "worst": float(g.min()),
                "median": float(g.median()),
                "best": float(g.max()),
            }
        )
    return pd.DataFrame(rows)


def scale_tables(runs_dir, params_path: str | Path, profile: str, reading: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The gap and cost tables of the figure: computed from the model (:func:`gap_table`,
    :func:`cost_table` over :func:`cell_configs`), or, drawn from the committed tables
    (:class:`aisle.experiments.figures.Committed`), read from them."""
    if isinstance(runs_dir, Committed):
        return runs_dir.table("scale", reading, "gap"), runs_dir.table("scale", reading, "cost")
    cells = cell_configs(params_path, profile, reading)
    return gap_table(cells), cost_table(cells)


def scale_metrics(df: pd.DataFrame, gap: pd.DataFrame, cost: pd.DataFrame, growth: pd.DataFrame) -> dict:
    """The figure's headline numbers: each scheme's mean ratio to the upper bound per size (over
    layouts), the local search's gap (worst, and the share of slots with the same association),
    the cost per slot and per training per size, and the fitted growth."""
    ratio = df.groupby(["scheme", "size_label"], sort=False).vs_upper_bound.mean()
    out = {"vs_upper_bound": {}, "gap": {}, "cost": {}, "growth": {}}
    for (scheme, size), v in ratio.items():
        out["vs_upper_bound"].setdefault(scheme, {})[size] = float(v)
    for (n, s), g in gap.groupby(["n_users", "n_irs"], sort=True) if len(gap) else ():
        out["gap"][_size_label(n, s)] = {
            "worst": float(g.gap.max()),
            "same_share": float(g.same.mean()),
            "slots": int(len(g)),
        }
    for (n, s), g in cost.groupby(["n_users", "n_irs"], sort=True):
        out["cost"][_size_label(n, s)] = {
            "evaluated_per_slot": float(g.evaluated_per_slot.mean()),
            "solved_per_slot": float(g.solved_per_slot.mean()),
            "training_slot_evaluations": float(g.training_slot_evaluations.mean()),
        }
    for r in growth.itertuples():
        if np.isfinite(r.b):
            out["growth"].setdefault(r.search, {})[r.cost] = {"a": float(r.a), "b": float(r.b), "sizes": int(r.sizes)}
    return out
