"""The tuning search (issue 25): the same budget for every learned scheme, and the rule that picks
each scheme's winner, written before the search ran (docs/model.md, tuning).

``figures.tuning`` lists, per learned scheme, a few configurations (dotted overrides of
``learning``; ``default``, which comes first, is params.yaml's own learning section) and, per profile, the
tuning layouts (``users_seeds``: users drawn from seeds no figure reports) and the training seeds.
Every configuration trains ``learning.episodes`` episodes at the default point of ``reading`` on
every layout with every seed, and is scored by the greedy evaluation's total EE that follows
(:func:`aisle.experiments.points.tuning_points`; its own run store and pipeline, ``tuning/dvc.yaml``,
``make tune``, never part of ``dvc repro``).

**The rule** (:func:`winners`): a configuration's score is the mean total EE over its runs (every
layout and seed); the highest score wins, but a score within 1 % (relative) of the highest is a
tie, and a tie goes to the configuration listed first (``default`` first, then in the order
written). A configuration with a failed run (a NaN or a missing run) cannot win. The winners go to
``learning.tuned`` in params.yaml by hand, with the table's path in a comment.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["TIE_RTOL", "tuning_data", "search_table", "winners"]

#: scores within this relative distance of the best are a tie (the rule above)
TIE_RTOL = 0.01


def tuning_data(runs_dir, reading: str) -> pd.DataFrame:
    """The tuning store's runs: scheme, config, order, users_seed, seed, total_ee, training
    episodes, rejected solver steps and C1-C11 violations of each greedy evaluation."""
    from .figures import Committed, load_index

    if isinstance(runs_dir, Committed):  # the committed figures/tuning_runs.csv
        return runs_dir.table("tuning", key="runs")
    df = load_index(runs_dir, reading)
    df = df[df.figure == "tuning"]
    if df.empty:
        raise ValueError(f"tuning: {runs_dir} holds no tuning runs (run `make tune` first)")
    x = pd.DataFrame(list(df.x), index=df.index)
    out = pd.concat([df[["scheme"]], x[["config", "order", "users_seed"]], df[["seed", "total_ee"]]], axis=1)
    out["solver_failures"] = df.solver_failures
    out["constraint_violations"] = df.constraint_violations
    return out.sort_values(["scheme", "order", "users_seed", "seed"]).reset_index(drop=True)


def search_table(df: pd.DataFrame, search: dict | None = None) -> pd.DataFrame:
    """One row per scheme and configuration: what it sets, its runs, mean, min and max total EE,
    its rank in the scheme and whether it wins (:func:`winners`).

    Parameters
    ----------
    df : DataFrame
        One row per tuning run: scheme, config, order (the configuration's place in its list),
        users_seed, seed, total_ee.
    search : dict, optional
        ``figures.tuning.search`` (scheme -> configuration -> overrides), for the ``sets`` column.
    """
    rows = []
    for (scheme, config), g in df.groupby(["scheme", "config"], sort=False):
        ee = g.total_ee.to_numpy(float)
        sets = ((search or {}).get(scheme) or {}).get(config) or {}
        rows.append(
            {
                "scheme": scheme,
                "config": config,
                "sets": "; ".join(f"{k}={v}" for k, v in sets.items()) or "-",
                "order": int(g.order.iloc[0]),
                "runs": len(ee),
                "mean_total_ee": float(np.mean(ee)) if np.all(np.isfinite(ee)) else np.nan,
                "min_total_ee": float(np.min(ee)),
                "max_total_ee": float(np.max(ee)),
            }
        )
    table = pd.DataFrame(rows).sort_values(["scheme", "order"]).reset_index(drop=True)
    won = winners(table)
    table["rank"] = table.groupby("scheme").mean_total_ee.rank(ascending=False, method="min").astype("Int64")
    table["winner"] = [won.get(s) == c for s, c in zip(table.scheme, table.config, strict=True)]
    return table


def winners(table: pd.DataFrame, runs_expected: dict | None = None) -> dict[str, str]:
    """Each scheme's winning configuration by the rule of the module docstring.

    Parameters
    ----------
    table : DataFrame
        scheme, config, order, runs, mean_total_ee (NaN: a failed run).
    runs_expected : dict, optional
        scheme -> the runs every configuration must have (default: the most any of its has).
    """
    out = {}
    for scheme, g in table.groupby("scheme", sort=False):
        g = g.sort_values("order")
        need = (runs_expected or {}).get(scheme, int(g.runs.max()))
        ok = g[(g.runs == need) & np.isfinite(g.mean_total_ee)]
        if ok.empty:
            continue
        best = float(ok.mean_total_ee.max())
        tied = ok[ok.mean_total_ee >= best - TIE_RTOL * abs(best)]
        out[scheme] = str(tied.config.iloc[0])
    return out
