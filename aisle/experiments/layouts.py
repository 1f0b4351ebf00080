"""The paper's ordering claims across user layouts: "holds in k of K", with a 95 % interval.

The paper's users are "randomly distributed"; one draw (``scenario.users_seed`` 7) decides the
figures' orderings. The ``layouts`` figure runs the default point for every seed of
``figures.layouts`` (each layout its own expert data and trainings) and this module counts, per
ordering claim (:data:`ORDERINGS`), the layouts in which it holds, with the Wilson score interval
for the share (z = 1.96).

The claims and how each is decided at one layout (total EE of the greedy evaluation, means over
training seeds):

==========================================  ======================================================
claim                                        holds when
==========================================  ======================================================
AISLE > FSD                                  EE(aisle) > EE(fsd)
FSD ≈ TDQ                                    |EE(fsd) - EE(tdq)| <= 10 % of the larger
TDQ > TPS                                    EE(tdq) > EE(tps)
AISLE within 0.8 % of the upper bound        |EE(aisle) / EE(upper_bound) - 1| <= 1 %
AISLE > random (beyond the paper)            EE(aisle) > EE(random)
the upper bound bounds planned (beyond)      EE(planned) <= EE(upper_bound)
==========================================  ======================================================

"≈" and "within" need a tolerance the paper does not give: 10 % and 1 % (its 0.8 % rounded up).
"""

from __future__ import annotations

import math

import pandas as pd

__all__ = ["ORDERINGS", "wilson", "layout_claims"]

#: claim -> (schemes it needs, the test at one layout on a scheme -> total EE mapping)
ORDERINGS = {
    "AISLE > FSD": (("aisle", "fsd"), lambda e: e["aisle"] > e["fsd"]),
    "FSD ≈ TDQ (within 10 %)": (("fsd", "tdq"), lambda e: abs(e["fsd"] - e["tdq"]) <= 0.1 * max(e["fsd"], e["tdq"])),
    "TDQ > TPS": (("tdq", "tps"), lambda e: e["tdq"] > e["tps"]),
    "AISLE within 0.8 % of the upper bound (1 %)": (
        ("aisle", "upper_bound"),
        lambda e: abs(e["aisle"] / e["upper_bound"] - 1.0) <= 0.01,
    ),
    "AISLE > random (beyond the paper)": (("aisle", "random"), lambda e: e["aisle"] > e["random"]),
    "the upper bound bounds planned (beyond the paper)": (
        ("planned", "upper_bound"),
        lambda e: e["planned"] <= e["upper_bound"],
    ),
    "FSD ≈ TDQ-DDPG (within 10 %; TDQ's continuous half)": (
        ("fsd", "tdq_ddpg"),
        lambda e: abs(e["fsd"] - e["tdq_ddpg"]) <= 0.1 * max(e["fsd"], e["tdq_ddpg"]),
    ),
    "TDQ > circle (beyond the paper: a floor in its own move set)": (
        ("tdq", "circle"),
        lambda e: e["tdq"] > e["circle"],
    ),
    "TDQ-DDPG > circle (beyond the paper)": (("tdq_ddpg", "circle"), lambda e: e["tdq_ddpg"] > e["circle"]),
    "TPS > circle (beyond the paper: a floor in its own move set)": (
        ("tps", "circle"),
        lambda e: e["tps"] > e["circle"],
    ),
    "AISLE > circle (beyond the paper)": (("aisle", "circle"), lambda e: e["aisle"] > e["circle"]),
}


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """The Wilson score interval of a share k/n (both ends in [0, 1]; (0, 1) when n = 0)."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def layout_claims(df: pd.DataFrame) -> pd.DataFrame:
    """One row per claim of :data:`ORDERINGS` whose schemes ``df`` holds: layouts in which it holds
    (k), layouts (K), the share and its 95 % Wilson interval. ``df``: the layouts figure's tidy
    table (scheme, x = users seed, seed, total_ee)."""
    ee = df.groupby(["x", "scheme"]).total_ee.mean().unstack("scheme")
    rows = []
    for claim, (needs, test) in ORDERINGS.items():
        if not set(needs) <= set(ee.columns):
            continue
        at = ee[list(needs)].dropna()
        k = int(sum(bool(test(row)) for _, row in at.iterrows()))
        lo, hi = wilson(k, len(at))
        rows.append({"claim": claim, "holds": k, "layouts": len(at), "share": k / len(at), "low": lo, "high": hi})
    return pd.DataFrame(rows)
