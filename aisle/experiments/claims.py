"""Each quantitative claim of the paper's §IV beside the number our figures give.

Read from the figures' CSVs and metrics (``figures_dir``), so the table says what the committed
figures show. Every row: the claim, the paper's number, ours, and one sentence on the difference
(its cause, where the model explains it; docs/model.md has the numbers behind the causes).

One table per reading (``figures/<reading>/claims.md``, :func:`claims_table`) and one beside them
with a column per reading (``figures/claims.md``, :func:`readings_table`).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis.plots import common_seeds
from ..analysis.style import SCHEME_LABEL, short_label
from ..numeric import require

__all__ = ["claims_table", "claims_markdown", "write_claims", "readings_table", "readings_markdown", "write_readings"]

_PAPER_ORDER = ["aisle", "fsd", "tdq", "tps"]
_NAMES = {s: short_label(s) for s in SCHEME_LABEL}


def _sweep(figures_dir: Path, name: str) -> pd.DataFrame:
    """A sweep figure's table, on the seeds every point has (the default point's extra seeds are
    its spread, not a better-sampled point: :func:`aisle.analysis.plots.common_seeds`)."""
    df = pd.read_csv(figures_dir / f"{name}.csv")
    return common_seeds(df) if "x_label" in df else df


def _mean(df, scheme, col="total_ee", by="x"):
    """Mean over seeds per sweep point of one scheme, NaN dropped: by numeric ``x`` (sorted) or by
    the point's text label (``by="x_label"``, e.g. the starts "(0, 0)")."""
    g = df[df.scheme == scheme]
    if by == "x":
        g = g.assign(x=pd.to_numeric(g.x, errors="coerce")).dropna(subset=["x"])
        return g.groupby("x")[col].mean().sort_index().dropna()
    return g.groupby(g.x_label.astype(str), sort=False)[col].mean().dropna()


def _pct(a, b):
    return 100.0 * (b - a) / a


def _where(keys) -> str:
    keys = list(keys)
    return ", ".join(keys) if keys else "none"


def _num(x: float) -> str:
    return f"{x:g}"


_LEARNED = ["aisle", "fsd", "tdq", "tdq_ddpg", "tps"]


def _floors(f5: pd.DataFrame, tj: dict | None = None):
    """The floors row: at the default point (the element count with the most seeds, Fig. 5's
    ``default_seeds``), how many training seeds of each learned scheme beat ``circle`` and
    ``hover`` (both deterministic); None without both floors there."""
    if not {"circle", "hover"} <= set(f5.scheme):
        return None
    x = f5.groupby("x").seed.nunique().idxmax()
    g = f5[f5.x == x]
    floor = {s: float(g[g.scheme == s].total_ee.iloc[0]) for s in ("circle", "hover")}
    parts, below = [], []
    for s in _LEARNED:
        ee = g[g.scheme == s].total_ee.to_numpy()
        if len(ee) == 0:
            continue
        n_c, n_h = int(np.sum(ee > floor["circle"])), int(np.sum(ee > floor["hover"]))
        parts.append(f"{_NAMES[s]} {n_c}/{len(ee)} above circle, {n_h}/{len(ee)} above hover")
        if n_c < len(ee):
            below.append(f"{_NAMES[s]} (mean {ee.mean():.3g})")
    note = (
        f"At {_num(x)}² elements: circle {floor['circle']:.3g}, hover {floor['hover']:.3g} bit/J/Hz. circle flies "
        "to the user nearest the start in TDQ's and TPS's own move set, descends to Z_min and orbits at the "
        "power-minimising speed, the association chosen each slot as the traversal does (aisle/learning/circle.py). "
    )
    note += (
        "Below circle in some seed: " + ", ".join(below) + ": a learned scheme there does worse than a plan it "
        "can represent (TDQ, TPS) or than the simplest flight (docs/model.md, floors)."
        if below
        else "Every learned scheme beats both floors in every seed."
    )
    starts = {k: v["start"] for k, v in ((tj or {}).get("planned", {}).get("starts") or {}).items() if "circle" in k}
    if starts:
        best = max(starts, key=starts.get)
        note += (
            " For reference only (not a floor): the planner's continuous circle starts (a V_max leg, then a circle; "
            f"planning.radius_m) with their initial allocation, before any improvement, give {starts[best]:.3g} at "
            f"best ({best.removeprefix('circle_')}; seed 0)."
        )
    return (
        "learned schemes above the floors circle and hover (beyond the paper)",
        "5, trajectories",
        "-",
        "; ".join(parts),
        note,
    )


def _seed_ordering(f5: pd.DataFrame):
    """The ordering row at the default point (the element count with the most seeds): each
    scheme's mean total EE over its training seeds with a 95 % Student-t interval of the mean
    (a deterministic scheme: its one value), the paper's pairs judged on the intervals; None with
    fewer than two seeds there."""
    from scipy import stats

    x = f5.groupby("x").seed.nunique().idxmax()
    g = f5[f5.x == x]
    if g.seed.nunique() < 2:
        return None
    est = {}
    for scheme, h in g.groupby("scheme", sort=False):
        ee = h.total_ee.to_numpy(float)
        half = stats.t.ppf(0.975, len(ee) - 1) * ee.std(ddof=1) / np.sqrt(len(ee)) if len(ee) > 1 else 0.0
        est[scheme] = (float(ee.mean()), float(half), len(ee))
    order = sorted(est, key=lambda k: -est[k][0])

    def fmt(k):
        m, h, n = est[k]
        return f"{_NAMES.get(k, k)} {m:.3g}" + (f" ± {h:.2g} (n = {n})" if n > 1 else "")

    def apart(a, b):  # a above b with the intervals apart
        return est[a][0] - est[a][1] > est[b][0] + est[b][1]

    pairs = []
    for a, b, rel in (("aisle", "fsd", ">"), ("fsd", "tdq", "≈"), ("fsd", "tdq_ddpg", "≈"), ("tdq", "tps", ">")):
        if a not in est or b not in est:
            continue
        if rel == ">":
            verdict = "holds" if apart(a, b) else ("reversed" if apart(b, a) else "not separated")
        else:
            close = abs(est[a][0] - est[b][0]) <= 0.1 * max(est[a][0], est[b][0])
            verdict = "holds (means within 10 %)" if close else "does not hold (means more than 10 % apart)"
        pairs.append(f"{_NAMES[a]} {rel} {_NAMES[b]}: {verdict}")
    return (
        "scheme ordering at the default point over training seeds (Fig. 5)",
        "5",
        "AISLE > FSD ≈ TDQ > TPS",
        " > ".join(fmt(k) for k in order),
        f"At {_num(x)}² elements, each seeded scheme (the learned ones over their training seeds, random over its "
        "draws: the figures' default_seeds) as the mean and a 95 % Student-t interval of it; the others are "
        "deterministic. " + "; ".join(pairs) + " (a '>' holds when the intervals lie apart).",
    )


def claims_table(figures_dir: str | Path) -> pd.DataFrame:
    """The claims table (columns claim, figure, paper, ours, note); every number in a note is read
    from the figures' CSVs and metrics. A claim whose points or schemes the figures lack is left out."""
    d = Path(figures_dir)
    rows = []

    def add(claim, figure, paper, ours, note):
        rows.append({"claim": claim, "figure": figure, "paper": paper, "ours": ours, "note": note})

    f4 = json.loads((d / "fig4_dataset_size.json").read_text())
    conv = {s: {int(k): v.get("converge_episode") for k, v in by.items()} for s, by in f4["by_size"].items()}
    unsettled = [
        _NAMES[s] for s in ("tdq", "tdq_ddpg", "tps") if s in conv and all(v is None for v in conv[s].values())
    ]
    # ordering over Figs. 5-8
    sweeps = {f: _sweep(d, f) for f in ("fig5_6_elements", "fig7_power", "fig8_slots")}
    means = pd.concat(sweeps.values()).groupby("scheme").total_ee.mean().dropna().sort_values(ascending=False)
    order = [s for s in means.index if s in _PAPER_ORDER]
    if order:
        full = " > ".join(f"{_NAMES.get(s, s)} {means[s]:.2f}" for s in means.index)
        note = f"Mean total EE over every sweep point: {full}. "
        if order == _PAPER_ORDER:
            note += "The order matches."
        elif "aisle" in means:
            above = [
                _NAMES[s]
                for s in means.index
                if s in ("fsd", "random", "planned", "circle") and means[s] > means["aisle"]
            ]
            if above and "upper_bound" in means:
                note += (
                    f"AISLE imitates the per-slot greedy expert (upper bound {means['upper_bound']:.2f}), which "
                    f"the reflected gain holds at an IRS (docs/model.md); {', '.join(above)} do better. "
                )
            if unsettled:
                note += f"{' and '.join(unsettled)}: training curves that do not settle in the episodes given (Fig. 4)."
        add(
            "scheme ordering (Figs. 5-8): AISLE > FSD ≈ TDQ > TPS",
            "5-8",
            "AISLE > FSD ≈ TDQ > TPS",
            " > ".join(_NAMES[s] for s in order),
            note.strip(),
        )
    # AISLE vs the upper bound (Fig. 4)
    gaps = {
        int(k): v["gap_to_upper_bound_pct"]
        for k, v in f4["by_size"].get("aisle", {}).items()
        if v.get("gap_to_upper_bound_pct") is not None
    }
    if gaps:
        smallest = min(gaps)
        add(
            "AISLE about 0.8 % from the upper bound (Fig. 4)",
            "4",
            "0.8 %",
            f"{gaps[smallest]:.2f} % at {smallest} pairs (range {min(gaps.values()):.2f} to {max(gaps.values()):.2f} % "
            f"over {len(gaps)} sizes)",
            "Same size of gap: AISLE learns the traversal's associations, and with the expert's associations the "
            "episode is the upper bound's; the remaining gap is slots where the greedy policy picks another one.",
        )
    # convergence (in episodes: wall times are the machine's, docs/benchmarks.md)
    a = conv.get("aisle", {})
    if a:
        lo, hi = min(a), max(a)
        episodes = f4["by_size"]["aisle"][str(lo)].get("training_episodes")
        fmt = lambda v: "not settled" if v is None else f"episode {v:.0f}"  # noqa: E731
        add(
            "AISLE converges in 12,619 s at 2000 pairs, 11,658 s at 6000",
            "4(f)",
            "12,619 s → 11,658 s",
            f"{fmt(a[lo])} at {lo} → {fmt(a[hi])} at {hi}" + (f" (of {episodes})" if episodes is not None else ""),
            "Counted in training episodes, which a rerun reproduces; how long an episode takes here is in "
            "docs/benchmarks.md (seconds, against the paper's hours: subproblems compiled and warm-started). "
            "When it counts as converged depends on when the soft policy stops straying from the expert "
            "(the spikes of Fig. 4), and learning starts only once the online replay holds as many transitions as "
            "the expert set.",
        )
        f_ = conv.get("fsd", {})
        faster = [k for k in a if f_.get(k) is not None and a[k] is not None and f_[k] < a[k]]
        add(
            "FSD converges faster than AISLE (Fig. 4(f))",
            "4(f)",
            "at every size",
            f"in fewer episodes at {len(faster)} of {len(a)} sizes"
            + (f" ({', '.join(str(k) for k in sorted(faster))} pairs)" if faster else ""),
            "FSD's P3 keeps one order and only optimises powers, so each of its slots is also cheaper to "
            "compute; whether it settles in fewer episodes depends on when its soft policy stops straying.",
        )
    # elements
    f5 = sweeps["fig5_6_elements"]
    ae, ue = _mean(f5, "aisle"), _mean(f5, "upper_bound")
    if {100, 250} <= set(ae.index):
        trapped = {50, 100} <= set(ue.index) and ue[100] < ue[50]
        add(
            "+49.9 % EE from 100² to 250² elements (AISLE, Fig. 5)",
            "5",
            "+49.9 %",
            f"{_pct(ae[100], ae[250]):+.1f} %",
            f"From {ae[100]:.3g} to {ae[250]:.3g} bit/J/Hz"
            + (
                f": at 100² the upper bound (AISLE's expert) is below its own {ue[50]:.3g} at 50² (the trap, "
                "docs/model.md), so the sweep starts low and the relative rise is large."
                if trapped
                else ": the reflected term grows as the square of the element count."
            ),
        )
    if len(ue) > 1:
        steps = zip(ue.index[:-1], ue.index[1:], strict=True)
        falls = [f"{_num(k0)}² → {_num(k1)}²" for k0, k1 in steps if ue[k1] < ue[k0]]
        add(
            "more elements, more EE (Fig. 5)",
            "5",
            "rises at every step",
            "upper bound " + " → ".join(f"{v:.3g}" for v in ue.to_numpy()),
            (
                "Falls at " + ", ".join(falls) + ": with more elements the reflected gain near an IRS can hold the "
                "per-slot greedy UAV there (docs/model.md, the trap)."
            )
            if falls
            else f"Rises at every step, as in the paper ({ue.iloc[0]:.3g} → {ue.iloc[-1]:.3g} bit/J/Hz).",
        )
    thr = _mean(f5, "aisle", "avg_effective_throughput")
    if len(thr) > 1:
        add(
            "effective-throughput steps shrink from 1.4 to 0.9 bit/s/Hz (Fig. 6)",
            "6",
            "1.4 → 0.9",
            " → ".join(f"{s:+.2f}" for s in np.diff(thr.to_numpy())),
            "Two element counts give one step: no trend to set beside the paper's."
            if len(thr) == 2
            else "The steps shrink at every element count, as in the paper: more slots clear R_min = 1 bit/s/Hz "
            "until nearly all do."
            if len(thr) > 2
            and bool(np.all(np.diff(np.diff(thr.to_numpy())) < 0))
            and bool(np.all(np.diff(thr.to_numpy()) > 0))
            else "The SNR here is lower than the paper's (docs/model.md, readings), so fewer slots clear R_min = 1 "
            "bit/s/Hz and the steps follow where the UAV ends up, not a saturating probability.",
        )
    # power
    f7 = sweeps["fig7_power"]
    ap, up = _mean(f7, "aisle"), _mean(f7, "upper_bound")
    if {20, 30} <= set(ap.index):
        note = ""
        if {20, 30} <= set(up.index):
            off = [f"{_num(k)} dBm" for k in ap.index if k in up.index and abs(_pct(up[k], ap[k])) > 5]
            gain = _pct(up[20], up[30])
            why = (
                "close to the paper's: at this SNR ten times the power buys that much rate, and the transmit "
                "power stays small beside the flight power"
                if abs(gain - 55.6) <= 10
                else "at low SNR the rate grows almost linearly with the transmit power, which stays far below "
                "the flight power"
            )
            note = f"The upper bound rises {gain:+.0f} % too, {why}" + (
                f"; AISLE departs from its expert by more than 5 % at {_where(off)}." if off else "."
            )
        add(
            "+55.6 % EE from 20 to 30 dBm (AISLE, Fig. 7)",
            "7",
            "+55.6 %",
            f"{_pct(ap[20], ap[30]):+.1f} %",
            note or "The upper bound is not in this figure.",
        )
    # slots
    f8 = sweeps["fig8_slots"]
    a8, t8 = _mean(f8, "aisle"), _mean(f8, "tdq")
    if len(a8) > 1:
        per200 = float(np.mean(np.diff(a8.to_numpy()) / np.diff(a8.index.to_numpy()) * 200))
        add(
            "about +7 bit/J/Hz per extra 200 slots (AISLE, Fig. 8)",
            "8",
            "+7 per 200 slots",
            f"{per200:+.2f} per 200 slots",
            f"A settled slot gives {per200 / 200:.4f} bit/J/Hz here against the paper's 7/200 = 0.035: "
            + (
                "these constants give a lower SNR than the paper's (docs/model.md, readings)."
                if per200 < 7.0
                else "these constants give a higher per-slot EE than the paper's (docs/model.md, readings)."
            ),
        )
    if len(a8) > 1 and a8.index.equals(t8.index):
        g = (a8 - t8).to_numpy()
        add(
            "AISLE − TDQ gap widens from 0.08 to 1.55 bit/J/Hz (Fig. 8)",
            "8",
            "0.08 → 1.55",
            f"{g[0]:.2f} → {g[-1]:.2f}",
            "Widens because both per-slot EEs are roughly constant once settled; its size follows how far from the "
            "users TDQ's greedy path settles.",
        )
    # starts
    f9 = _sweep(d, "fig9_start")
    a9, s9 = _mean(f9, "aisle", by="x_label"), _mean(f9, "fsd", by="x_label")
    rel = {k: _pct(a9[k], s9[k]) for k in a9.index if k in s9.index and a9[k] != 0}
    if rel:
        close = [k for k, v in rel.items() if abs(v) <= 10]
        above = [k for k, v in rel.items() if v > 10]
        below = [k for k, v in rel.items() if v < -10]
        add(
            "FSD close to AISLE from (0, 0) and (0, 500), not from (500, 0) and (500, 500) (Fig. 9)",
            "9",
            "close, close, apart, apart",
            ", ".join(f"{k}: {v:+.0f} %" for k, v in rel.items()),
            f"Within 10 % from {_where(close)}; FSD above AISLE from {_where(above)}, below from {_where(below)}. "
            "FSD keeps the order of the first slot for the whole flight and AISLE imitates the greedy expert, so "
            "which is ahead follows which of them an IRS holds from that start.",
        )
    tp, td = _mean(f9, "tps", by="x_label"), _mean(f9, "tdq", by="x_label")
    common = [k for k in tp.index if k in td.index]
    if common:
        above = [k for k in common if tp[k] > td[k]]
        add(
            "TPS above TDQ only from (0, 500) (Fig. 9)",
            "9",
            "(0, 500) only",
            _where(above),
            ("Both DQN baselines' training curves do not settle in the episodes given (Fig. 4); " if unsettled else "")
            + "their ordering from a start is not stable across seeds (docs/benchmarks.md).",
        )
    # the upper bound against the trajectory-level result
    tj = json.loads((d / "trajectories.json").read_text())
    if "planned" in tj and "upper_bound" in tj:
        ratio = tj["planned"]["total_ee"] / tj["upper_bound"]["total_ee"]
        add(
            "the upper bound bounds the schemes (Figs. 4-9)",
            "4-9, trajectories",
            "an upper bound",
            f"planned {tj['planned']['total_ee']:.3g} = {ratio:.2f} × upper bound {tj['upper_bound']['total_ee']:.3g}",
            _planned_note(tj["planned"], ratio),
        )
    # the floors: the fixed circle plan and hover, against every seed of each learned scheme
    f5_all = pd.read_csv(d / "fig5_6_elements.csv")
    floors = _floors(f5_all, tj)
    if floors is not None:
        add(*floors)
    # the ordering at the default point, over the training seeds
    seeded = _seed_ordering(f5_all)
    if seeded is not None:
        add(*seeded)
    # where the learned schemes' greedy paths end (issue 25: within 60 m of a user or an IRS)
    ends = {s: tj[s]["end_to_nearest_site_m"] for s in _LEARNED if "end_to_nearest_site_m" in tj.get(s, {})}
    if ends:
        far = [_NAMES[s] for s, v in ends.items() if v > 60.0]
        add(
            "learned greedy paths end beside a user or an IRS (beyond the paper; within 60 m)",
            "trajectories",
            "-",
            ", ".join(f"{_NAMES[s]} {v:.0f} m" for s, v in ends.items()),
            "The horizontal distance from each learned scheme's last position to the nearest user or IRS at the "
            "default point (seed 0). "
            + (
                f"{', '.join(far)} end{'s' if len(far) == 1 else ''} farther than 60 m: a path that serves no one."
                if far
                else "Every one ends within 60 m."
            ),
        )
    # the ordering once every trained scheme has trained until it settled (the settling figure)
    if (d / "settling.csv").is_file():
        st = pd.read_csv(d / "settling.csv")
        done = st[st.run == "settled"].groupby("scheme", sort=False)
        ee = done.total_ee.mean()
        order = [s for s in ee.sort_values(ascending=False).index if s in _LEARNED]
        if order:
            eps = done.training_episodes.max()
            ok = done.settled.all()
            how = ", ".join(
                f"{_NAMES[s]} {ee[s]:.2f} ({eps[s]} episodes{'' if ok[s] else ', not settled'})" for s in order
            )
            add(
                "scheme ordering with every learned scheme trained until it settles (default point)",
                "settling",
                "AISLE > FSD ≈ TDQ > TPS",
                " > ".join(_NAMES[s] for s in order),
                f"Total EE after training on until the greedy evaluations settle or the cap: {how}. "
                "Settled is judged on greedy evaluations made during training (learning.settle_every, "
                "learning.settle_window, 1 %), not on the exploring training curve; one training seed, one "
                "layout (figures.settling, docs/model.md).",
            )
    # the near field: the default point's episodes with every element's own path (the near_field view)
    if (d / "near_field.json").is_file():
        nf = json.loads((d / "near_field.json").read_text())
        kept = {s: m["plane_over_model"] for s, m in nf.items()}
        focus = max(abs(m["focus_over_model"] - 1.0) for m in nf.values())
        designed = sorted(nf, key=lambda s: -nf[s]["model_total_ee"])
        under = sorted(nf, key=lambda s: -nf[s]["plane_total_ee"])
        behind = {s: m["behind_facade_share"] for s, m in nf.items() if m["behind_facade_share"] > 0}
        note = (
            "Each scheme's episode of the trajectories figure with every IRS element's own spherical-wave path "
            "(a facade array facing the users' centroid, isotropic two-sided elements, nothing blocked; "
            "aisle/model/near_field.py). Share of its designed total EE that eq. (10)'s plane-wave phases keep: "
            + ", ".join(f"{_NAMES.get(s, s)} {kept[s]:.2f}" for s in designed)
            + ". Ordered as designed: "
            + " > ".join(_NAMES.get(s, s) for s in designed)
            + "; under eq. (10)'s phases: "
            + " > ".join(_NAMES.get(s, s) for s in under)
            + ("" if designed == under else " (the ordering changes)")
            + ". "
        )
        note += (
            f"With per-element focusing every scheme's total EE stays within {_pct_up(focus)} % of its design: "
            "the figures hold for an IRS that focuses each element, not for eq. (10)'s phases."
            if focus < 0.02
            else f"Even per-element focusing moves a total EE by up to {_pct_up(focus)} %."
        )
        if behind:
            note += (
                " Served user-slots with the UAV or the user behind the serving facade (which a real wall would "
                "shadow): " + ", ".join(f"{_NAMES.get(s, s)} {100 * v:.0f} %" for s, v in behind.items()) + "."
            )
        add(
            "the share of each designed total EE the IRSs' near field leaves (beyond the paper; default point)",
            "near_field",
            "-",
            f"eq. (10)'s phases keep {min(kept.values()):.2f}-{max(kept.values()):.2f}; focusing within "
            f"{_pct_up(focus)} %",
            note,
        )
    # the orderings across user layouts (the layouts figure), k of K with a 95 % interval
    if (d / "layouts_claims.csv").is_file():
        lay = pd.read_csv(d / "layouts_claims.csv")
        for r in lay.itertuples():
            beyond = "beyond the paper" in r.claim
            add(
                f"{r.claim}, across user layouts",
                "layouts",
                "-" if beyond else "holds (one layout)",
                f"{r.holds} of {r.layouts} layouts (95 % interval {100 * r.low:.0f}-{100 * r.high:.0f} %)",
                "The default point for each users seed of figures.layouts, each with its own expert data and "
                "trainings (one training seed); the test of each claim and its tolerance are in "
                "aisle/experiments/layouts.py. A claim that holds in every layout of a few has a wide interval.",
            )
    # beyond the paper's sizes (the scale figure): AISLE against the upper bound at each N x S
    if (d / "scale_claims.csv").is_file():
        for r in pd.read_csv(d / "scale_claims.csv").itertuples():
            add(
                f"{r.claim} (beyond the paper)",
                "scale",
                "-",
                f"{r.holds} of {r.layouts} layouts (AISLE / upper bound: worst {r.worst:.3f}, median {r.median:.3f}, "
                f"best {r.best:.3f})",
                "The scale study (figures.scale): N users drawn from each users seed, the documented sites of S "
                "IRSs, the expert's association searched locally past S^N = 64 and the agents' heads factored "
                "there; AISLE's total EE over the upper bound's at the same layout (seeds averaged), against "
                "the one-sided tolerance fixed before the run (aisle/experiments/scale.py, WITHIN); above 1 AISLE "
                "beats the per-slot bound.",
            )
    return pd.DataFrame(rows)


def _pct_up(share: float) -> str:
    """``share`` (a fraction) as a percentage with two decimals, rounded up: a bound stated as
    "within x %" never reads below the value it bounds (0.00128 -> "0.13")."""
    if not math.isfinite(share):
        return "nan"
    return f"{math.ceil(100 * share * 100 - 1e-9) / 100:.2f}"


def _planned_note(planned: dict, ratio: float) -> str:
    """What the trajectory-level plan did against the per-slot greedy upper bound, read from its
    starts (the planner keeps the start best after its first round, aisle/planning/planner.py)."""
    if ratio <= 1:
        return "The trajectory-level plan does not beat the per-slot greedy run here."
    starts = planned.get("starts") or {}
    best = planned.get("best_start")  # the planner's own choice (it keeps the earlier start on a near tie)
    if best is None and starts:
        best = max(starts, key=lambda k: starts[k]["first_round"])
    head = "The paper's upper bound is the per-slot greedy optimum; planning all slots at once (aisle/planning/) "
    if "end_to_nearest_site_m" not in planned:
        return head + "does better."
    end = f"{planned['end_to_nearest_site_m']:.0f} m from the nearest user or IRS"
    if best == "greedy":
        return head + f"does best from that greedy path itself and refines it in place, ending {end}."
    if best is not None and best.startswith("circle_user"):
        return (
            head + f"does best from its start over user {best.removeprefix('circle_user')} (fly there and circle): "
            f"it leaves the IRS that holds the greedy path and ends {end}."
        )
    return head + f"ends {end}."


def claims_markdown(table: pd.DataFrame, profile: str, reading: str | None = None) -> str:
    under = f", reading {reading}" if reading else ""
    lines = [
        f"# The paper's claims beside ours ({profile} profile{under})",
        "",
        "Generated by `notebooks/claims.py` from the figures' CSVs; the causes are in docs/model.md.",
        "",
        "| claim | figure | paper | ours | note |",
        "|---|---|---|---|---|",
    ]
    for r in table.itertuples():
        lines.append(f"| {r.claim} | {r.figure} | {r.paper} | {r.ours} | {r.note} |")
    return "\n".join(lines) + "\n"


def write_claims(table: pd.DataFrame, out_dir: str | Path | None, profile: str, reading: str | None = None) -> None:
    """``claims.csv``, ``claims.md`` and ``claims.json`` (claim -> paper, ours: DVC metrics) in
    ``out_dir``; nothing when it is None (an interactive run)."""
    if out_dir is None:
        return
    require(f"the claims in {out_dir}")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    table.to_csv(out / "claims.csv", index=False)
    (out / "claims.md").write_text(claims_markdown(table, profile, reading))
    (out / "claims.json").write_text(table.set_index("claim")[["paper", "ours"]].to_json(indent=2) + "\n")


def readings_table(tables: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """One row per claim, a column of ours per reading (``tables``: reading -> its
    :func:`claims_table`), in the first reading's order; a claim a reading's figures lack is empty
    there."""
    out = None
    for reading, t in tables.items():
        part = t[["claim", "figure", "paper", "ours"]].rename(columns={"ours": reading})
        out = part if out is None else out.merge(part, on=["claim", "figure", "paper"], how="outer")
    order = list(dict.fromkeys(c for t in tables.values() for c in t.claim))  # an outer merge sorts its keys
    return out.set_index("claim").loc[order].reset_index().fillna("")


def readings_markdown(table: pd.DataFrame, profile: str, notes: dict[str, str]) -> str:
    """The claims under every reading: one table, then each reading's notes (``notes``: reading ->
    the path of its claims.md, relative to this file)."""
    names = [c for c in table.columns if c not in ("claim", "figure", "paper")]
    lines = [
        f"# The paper's claims under each reading ({profile} profile)",
        "",
        "A reading is a set of the constants the paper leaves ambiguous (`experiments.readings` in params.yaml; "
        "docs/model.md, readings). Generated by `notebooks/claims.py`; each reading's table, with a sentence on "
        "every difference, is linked below.",
        "",
        "| claim | figure | paper | " + " | ".join(names) + " |",
        "|---|---|---|" + "---|" * len(names),
    ]
    for row in table.to_dict("records"):
        cells = [row["claim"], row["figure"], row["paper"], *(row[n] for n in names)]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")
    lines += ["", "Notes: " + ", ".join(f"[{n}]({path})" for n, path in notes.items()) + "."]
    return "\n".join(lines) + "\n"


def write_readings(table: pd.DataFrame, out_dir: str | Path | None, profile: str) -> None:
    """``claims.md``, ``claims.csv`` and ``claims.json`` (claim -> paper and ours per reading) in
    ``out_dir``, beside the readings' directories; nothing when it is None."""
    if out_dir is None:
        return
    require(f"the claims in {out_dir}")
    out = Path(out_dir)
    names = [c for c in table.columns if c not in ("claim", "figure", "paper")]
    table.to_csv(out / "claims.csv", index=False)
    (out / "claims.md").write_text(readings_markdown(table, profile, {n: f"{n}/claims.md" for n in names}))
    (out / "claims.json").write_text(table.set_index("claim")[["paper", *names]].to_json(indent=2) + "\n")
