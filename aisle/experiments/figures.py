"""The numbers behind each figure, read from the run store (:mod:`aisle.experiments.runner`).

Every function returns tidy pandas DataFrames (what the figure plots, written as its CSV) and a
dict of headline numbers (its metrics JSON). Notebooks call these and :mod:`aisle.analysis.plots`; they hold
no model code.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import zlib
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis import plots
from ..analysis.style import save_figure, stamp_figure
from ..config import Scenario
from ..files import read_record
from ..model.decide import argmax_tied
from ..model.episode import Episode
from ..model.fading import faded_episode, served
from ..numeric import require
from ..results import read_slots_csv

__all__ = [
    "Committed",
    "runs_path",
    "store_profile",
    "describe",
    "store_readings",
    "load_index",
    "fig4_data",
    "sweep_data",
    "sweep_outputs",
    "sweep_table",
    "trajectories_data",
    "trajectories_view",
    "episode_table",
    "settling_data",
    "qos_data",
    "fading_data",
    "near_field_data",
    "figure_metrics",
    "write_outputs",
    "X_LABEL",
]

#: Tick labels of a sweep's x where its numbers are not what they count (elements: per side).
X_FORMAT = {"fig5_6_elements": "{:g}²"}

#: The x-axis of each sweep figure.
X_LABEL = {
    "fig4_dataset_size": "expert dataset size (pairs)",
    "fig5_6_elements": "elements per IRS, J_b x J_I (J_b = J_I)",
    "fig7_power": "p_max (dBm)",
    "fig8_slots": "slots T",
    "fig9_start": "UAV start (x, y) (m)",
    "qos": "rate floor (bit/s/Hz)",
}


#: What makes each profile's run store (the command a notebook names when it finds none).
MAKE_STORE = {"quick": "make quick", "paper": "make repro"}
#: Where each profile's figures are committed, beside the params file.
FIGURES_DIR = {"paper": "figures", "quick": "figures/quick"}


@dataclasses.dataclass(frozen=True)
class Committed:
    """A profile's committed figure outputs (``figures/`` or ``figures/quick/``): what a figure
    notebook draws from where that profile's run store is absent (a clone, a new machine). Every
    number a figure plots is in the CSV beside it (:func:`write_outputs`), so each data function of
    this module given a ``Committed`` reads that table instead of the store; nothing is
    recomputed, and a style change needs no runs."""

    profile: str
    folder: Path

    def __post_init__(self):
        object.__setattr__(self, "folder", Path(self.folder))

    def path(self, name: str, reading: str | None = None, key: str | None = None, ext: str = "csv") -> Path:
        """``<folder>[/<reading>]/<name>[_<key>].<ext>``; FileNotFoundError names the file."""
        stem = f"{name}_{key}" if key else name
        path = (self.folder / reading if reading else self.folder) / f"{stem}.{ext}"
        if not path.is_file():
            raise FileNotFoundError(
                f"no committed table {path}: run `{MAKE_STORE.get(self.profile, 'dvc repro')}` to make its run store"
            )
        return path

    def table(self, name: str, reading: str | None = None, key: str | None = None) -> pd.DataFrame:
        """A committed CSV as its figure wrote it: labels as text, a list-valued x (a start) as a list."""
        df = pd.read_csv(self.path(name, reading, key), dtype={"x_label": str})
        if "x" in df and not pd.api.types.is_numeric_dtype(df.x):
            parse = [json.loads(v) if isinstance(v, str) and v.startswith("[") else v for v in df.x]
            df["x"] = pd.Series(parse, index=df.index, dtype=object)
        return df

    def metrics(self, name: str, reading: str | None = None) -> dict:
        """A committed figure's headline numbers (its JSON)."""
        return json.loads(self.path(name, reading, ext="json").read_text())


def runs_path(
    params_path: str | Path, profile: str, runs_dir: str | Path | None = None, store: str = "runs"
) -> Path | Committed:
    """What a notebook reads: ``runs_dir`` if given (the pipeline gives it), else the run store
    ``results/<profile>/<store>`` beside the params file (``runs``, ``calibration`` or ``tuning``).
    Run by hand on a clone that lacks that store, a notebook draws the profile's committed figure
    tables (:class:`Committed`), saying so in its output; with neither, FileNotFoundError names
    the command that makes the store."""
    if runs_dir:
        return Path(runs_dir)
    root = Path(params_path).parent
    want = root / "results" / profile / store
    if (want / "index.json").is_file():
        return want
    folder = root / FIGURES_DIR.get(profile, f"figures/{profile}")
    others = {root / d for p, d in FIGURES_DIR.items() if p != profile}  # figures/quick/ is not the paper's
    if folder.is_dir() and any(not set(f.parents) & others for f in folder.rglob("*.csv")):
        print(
            f"NOTE: no {profile} run store here ({want}); drawing the committed tables in {folder} "
            f"(`{MAKE_STORE.get(profile, 'dvc repro')}` makes the store, `make pull` fetches it)"
        )
        return Committed(profile, folder)
    make = "make tune" if store == "tuning" else MAKE_STORE.get(profile, "dvc repro")
    raise FileNotFoundError(
        f"no run store at {want}: run `{make}` first (or `make quick`, minutes, and set profile = 'quick')"
    )


def store_profile(runs_dir: str | Path | Committed) -> str:
    """The profile whose runs a store holds (``paper`` or ``quick``), as its index records it."""
    if isinstance(runs_dir, Committed):
        return runs_dir.profile
    return json.loads((Path(runs_dir) / "index.json").read_text())["profile"]


def describe(runs_dir: str | Path | Committed, reading: str | None = None) -> str:
    """A notebook's first line: the profile shown, the reading and where the numbers come from
    (a run store, or the committed tables when there is none)."""
    shown = f"profile {store_profile(runs_dir)}" + (f", reading {reading}" if reading else "")
    if isinstance(runs_dir, Committed):
        return f"{shown}; drawn from the committed tables in {runs_dir.folder} (no run store here)"
    return f"{shown}; runs from {runs_dir}"


def store_readings(runs_dir: str | Path) -> list[str]:
    """The readings a run store holds (``experiments.readings``), in params.yaml's order."""
    index = json.loads((Path(runs_dir) / "index.json").read_text())
    return list(dict.fromkeys(p["reading"] for p in index["points"]))


def load_index(runs_dir: str | Path, reading: str | None = None) -> pd.DataFrame:
    """Every point of one reading (default: the store's first) with its evaluation's summary
    numbers (one row per point). The wall times (``train_wall_s``, ``converge_wall_s``) are NaN
    where the store has none (restored from the DVC cache); no figure output carries them (a rerun
    must write the same bytes)."""
    runs_dir = Path(runs_dir)
    index = json.loads((runs_dir / "index.json").read_text())
    held = list(dict.fromkeys(p["reading"] for p in index["points"]))
    reading = held[0] if reading is None else reading
    if reading not in held:
        raise ValueError(f"reading: {runs_dir} holds no reading {reading!r}; it holds {held}")
    rows = []
    for p in index["points"]:
        if p["reading"] != reading:
            continue
        s = read_record(runs_dir / "eval" / p["eval_key"] / "summary.json")
        rows.append(
            {
                "reading": p["reading"],
                "figure": p["figure"],
                "x": p["x"],
                "scheme": p["scheme"],
                "seed": p["seed"],
                "eval_key": p["eval_key"],
                "train_key": p["train_key"],
                "total_ee": s["total_ee"],
                "avg_effective_throughput": s["avg_effective_throughput"],
                "train_wall_s": s.get("train_wall_s"),
                "converge_wall_s": s.get("converge_wall_s"),
                "converge_episode": s["converge_episode"],
                "training_episodes": s["training_episodes"],
                "solver_failures": s["solver_failures"],
                "constraint_violations": s["constraint_violations"],
                "slots": s["slots"],
            }
        )
    return pd.DataFrame(rows)


def _x_text(x) -> str:
    return f"({x[0]:g}, {x[1]:g})" if isinstance(x, list) else str(x)


def sweep_data(runs_dir: str | Path, figure: str, reading: str | None = None) -> pd.DataFrame:
    """Total EE and average effective throughput of every scheme at every sweep value (and seed),
    and the total EE over the upper bound's at that value (``vs_upper_bound``: its mean over the
    upper bound's seeds; NaN in a sweep without it)."""
    if isinstance(runs_dir, Committed):
        df = runs_dir.table(figure, reading)
    else:
        df = load_index(runs_dir, reading)
        df = df[df.figure == figure].copy()
        df["x_label"] = df.x.map(_x_text)
    bound = df[df.scheme == "upper_bound"].groupby("x_label").total_ee.mean()
    df["vs_upper_bound"] = df.total_ee / df.x_label.map(bound)  # NaN where no upper bound ran
    cols = [
        "reading",
        "figure",
        "scheme",
        "x",
        "x_label",
        "seed",
        "total_ee",
        "avg_effective_throughput",
        "vs_upper_bound",
        "slots",
        "converge_episode",
        "solver_failures",
        "constraint_violations",
    ]
    return df[cols].reset_index(drop=True)


def training_curve(runs_dir: Path, train_key: str) -> list[dict]:
    """A stored training's curve: one {episode, total_ee, greedy_ee} per training episode
    (``greedy_ee`` NaN where no greedy evaluation was made)."""
    with open(Path(runs_dir) / "train" / train_key / "training.csv", newline="") as fh:
        return [
            {
                "episode": int(row["episode"]),
                "total_ee": float(row["total_ee"]),
                "greedy_ee": float(row.get("greedy_ee") or "nan"),
            }
            for row in csv.DictReader(fh)
        ]


def fig4_data(runs_dir: str | Path, reading: str | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Fig. 4: every trained scheme's training curve at every dataset size, and the episode after
    which it settled; the line scheme's (the upper bound's) total EE. No wall times: they differ
    on every run (docs/benchmarks.md has them).

    Returns
    -------
    curves : DataFrame
        scheme, expert_pairs, seed, episode, total_ee.
    points : DataFrame
        One row per point: scheme, expert_pairs (None for the line), seed, total_ee (greedy
        evaluation), converge_episode (None: never settled), training_episodes.
    """
    if isinstance(runs_dir, Committed):  # the figure's CSV: its curves and points, one below the other
        table = runs_dir.table("fig4_dataset_size", reading)  # one CSV for both: counts read back as floats
        whole = {"expert_pairs": "Int64", "seed": "Int64", "episode": "Int64", "training_episodes": "Int64"}
        table = table.astype({k: v for k, v in whole.items() if k in table})
        curves = table[table.kind == "curve"][["scheme", "expert_pairs", "seed", "episode", "total_ee"]]
        points = table[table.kind == "point"][
            ["scheme", "expert_pairs", "seed", "total_ee", "converge_episode", "training_episodes"]
        ]
        return curves.reset_index(drop=True), points.reset_index(drop=True)
    runs_dir = Path(runs_dir)
    df = load_index(runs_dir, reading)
    df = df[df.figure == "fig4_dataset_size"]
    curves = []
    for _, r in df[df.train_key.notna()].iterrows():
        curves += [
            {
                "scheme": r.scheme,
                "expert_pairs": r.x,
                "seed": r.seed,
                "episode": row["episode"],
                "total_ee": row["total_ee"],
            }
            for row in training_curve(runs_dir, r.train_key)
        ]
    points = df.rename(columns={"x": "expert_pairs"})[
        ["scheme", "expert_pairs", "seed", "total_ee", "converge_episode", "training_episodes"]
    ]
    return pd.DataFrame(curves), points.reset_index(drop=True)


def settling_data(runs_dir: str | Path, window: int, tol: float, reading: str | None = None):
    """The settling figure: each trained scheme at the default point trained for the fixed count
    (``learning.episodes``) and until it settled (or the cap), its training curve, the greedy
    evaluations made during training, and its final greedy evaluation. ``settled``: the last
    ``window`` greedy evaluations lie within ``tol`` of their mean (:func:`aisle.learning.log.settled`
    on ``greedy_ee``, the rule that stops the capped training), checked on each run's own log; the
    fixed count makes no evaluations, so it is judged on the capped run's evaluations over its first
    ``learning.episodes`` episodes (the same training up to there: evaluating changes nothing).

    Returns
    -------
    curves : DataFrame
        scheme, run ("fixed" or "settled"), seed, episode, total_ee, greedy_ee (NaN between
        evaluations).
    points : DataFrame
        scheme, run, seed, cap (None for the fixed count), training_episodes, settled, total_ee.
    """
    from ..learning.log import settled

    if isinstance(runs_dir, Committed):  # the figure's points, and its curves beside them
        points = runs_dir.table("settling", reading)
        points["cap"] = points["cap"].astype("Int64")
        return runs_dir.table("settling", reading, "curves"), points
    runs_dir = Path(runs_dir)
    df = load_index(runs_dir, reading)
    df = df[(df.figure == "settling") & df.train_key.notna()]
    is_fixed = df.x.map(lambda x: x is None or (isinstance(x, float) and np.isnan(x)))
    logs = {r.train_key: training_curve(runs_dir, r.train_key) for r in df.itertuples()}
    curves, points = [], []
    for (_, r), fixed in zip(df.iterrows(), is_fixed, strict=True):
        log = logs[r.train_key]
        run = "fixed" if fixed else "settled"
        curves += [{"scheme": r.scheme, "run": run, "seed": r.seed, **row} for row in log]
        if fixed:  # no evaluations of its own: the capped run's, over the same first episodes (the same training)
            capped = df[~is_fixed & (df.scheme == r.scheme) & (df.seed == r.seed)]
            judged = logs[capped.train_key.iloc[0]][: len(log)] if len(capped) else []
        else:
            judged = log
        points.append(
            {
                "scheme": r.scheme,
                "run": run,
                "seed": r.seed,
                "cap": None if fixed else int(r.x),
                "training_episodes": int(r.training_episodes),
                "settled": settled(judged, window, tol, "greedy_ee"),
                "total_ee": r.total_ee,
            }
        )
    if not points:
        raise ValueError(f"settling: {runs_dir} holds no trained runs of the settling figure (run its stage first)")
    points = pd.DataFrame(points)
    points["cap"] = points["cap"].astype("Int64")  # integers, empty for the fixed count
    return pd.DataFrame(curves), points


def nearest_site_m(scenario, xyz) -> float:
    """The horizontal distance (m) from ``xyz`` to the nearest user or IRS of ``scenario``."""
    sites = np.vstack([scenario.users_xyz[:, :2], scenario.irs_xyz[:, :2]])
    return float(np.min(np.linalg.norm(sites - np.asarray(xyz, float)[:2], axis=1)))


def trajectories_data(runs_dir: str | Path, start_xyz, reading: str | None = None) -> dict[str, Episode]:
    """Every scheme's evaluation episode at the default point (seed 0 or the first seed)."""
    runs_dir = Path(runs_dir)
    df = load_index(runs_dir, reading)
    df = df[df.figure == "trajectories"].sort_values("seed")
    out = {}
    for _, r in df.drop_duplicates("scheme").iterrows():
        t = read_slots_csv(runs_dir / "eval" / r.eval_key / "slots.csv")
        out[r.scheme] = Episode(
            positions=np.vstack([np.asarray(start_xyz, float)[None], t["position"]]),
            assoc=t["assoc"],
            order=t["order"],
            powers_w=t["powers_w"],
            gains_w=t["gains_w"],
            rates_bps_hz=t["rates_bps_hz"],
            flight_power_w=t["p_flight_w"],
            transmit_power_w=t["p_comm_w"],
            ee=t["ee"],
            solver_failures=int(r.solver_failures),
        )
    return out


def _planning_record(runs_dir: str | Path, reading: str | None = None) -> dict:
    """The ``planning`` section of the trajectories figure's ``planned`` run (seed 0 or the
    first); empty without one."""
    runs_dir = Path(runs_dir)
    df = load_index(runs_dir, reading)
    df = df[(df.figure == "trajectories") & (df.scheme == "planned")].sort_values("seed")
    if df.empty:
        return {}
    return read_record(runs_dir / "eval" / df.eval_key.iloc[0] / "summary.json").get("planning") or {}


def planning_starts(runs_dir: str | Path, reading: str | None = None) -> dict:
    """The trajectories figure's ``planned`` run (seed 0 or the first): each of the planner's
    starts' total EE as made (the greedy run, and each user's continuous circle start with its
    initial allocation) and after its first round; empty without one."""
    return {
        name: {"start": v[0], "first_round": v[1]}
        for name, v in _planning_record(runs_dir, reading).get("starts", {}).items()
    }


def trajectories_view(runs_dir: str | Path | Committed, scenario, reading: str | None = None):
    """The trajectories figure's numbers: every scheme's episode at the default point as
    :func:`episode_table` (what the figure draws), and per scheme its total EE, last position and
    horizontal distance from there to the nearest user or IRS (and the planner's starts:
    :func:`planning_starts`). From a :class:`Committed`, its CSV and JSON."""
    if isinstance(runs_dir, Committed):
        return runs_dir.table("trajectories", reading), runs_dir.metrics("trajectories", reading)
    episodes = trajectories_data(runs_dir, scenario.start_xyz, reading)
    metrics = {
        name: {
            "total_ee": ep.total_ee,
            "last_position_m": ep.positions[-1].tolist(),
            "end_to_nearest_site_m": nearest_site_m(scenario, ep.positions[-1]),
        }
        for name, ep in episodes.items()
    }
    if (
        "planned" in metrics
    ):  # the planner's starts (its continuous circle starts among them), as made and after a round
        metrics["planned"]["starts"] = planning_starts(runs_dir, reading)
        metrics["planned"]["best_start"] = _planning_record(runs_dir, reading).get("best_start")  # the one it kept
    return episode_table(episodes), metrics


def episode_table(episodes: dict[str, Episode]) -> pd.DataFrame:
    """One row per scheme and slot: position after the slot (m), the served user (highest rate) and
    the slot EE, as the trajectory views plot them."""
    rows = []
    for name, ep in episodes.items():
        served = np.array([argmax_tied(r) for r in ep.rates_bps_hz])  # rates within the tie band: the first user
        for t in range(ep.slots):
            x, y, z = ep.positions[t + 1]
            rows.append(dict(scheme=name, t=t, x=x, y=y, z=z, served_user=int(served[t]), ee=ep.ee[t]))
    return pd.DataFrame(rows)


def qos_data(runs_dir: str | Path, reading: str | None = None) -> pd.DataFrame:
    """Per rate floor: total EE, the weakest user's mean rate and the share of slots in which every
    user gets the floor (to 1e-7 bit/s/Hz, P3's own tolerance), for each scheme (and seed)."""
    if isinstance(runs_dir, Committed):
        return runs_dir.table("qos", reading)
    runs_dir = Path(runs_dir)
    df = load_index(runs_dir, reading)
    df = df[df.figure == "qos"]
    rows = []
    for _, r in df.iterrows():
        t = read_slots_csv(runs_dir / "eval" / r.eval_key / "slots.csv")
        rates = t["rates_bps_hz"]
        rows.append(
            {
                "scheme": r.scheme,
                "min_rate_bps_hz": r.x,
                "seed": r.seed,
                "total_ee": r.total_ee,
                "weakest_user_mean_rate": float(rates.mean(axis=0).min()),
                "slots_floor_met": float(np.mean(np.all(rates >= r.x - 1e-7, axis=1))),
                "slots_all_users_served": float(np.mean(np.all(rates > 1e-6, axis=1))),
            }
        )
    return pd.DataFrame(rows)


def fading_data(
    runs_dir: str | Path, reading: str | None = None, draws: int = 200, seed: int = 0, figure: str = "fig5_6_elements"
) -> pd.DataFrame:
    """Every scheme's designed episode at each point of ``figure`` under ``draws`` draws of the
    Rician NLoS parts (:mod:`aisle.model.fading`, at the scenario's own K-factors): the LoS total
    EE and share of served user-slots below R_min (the design), the faded mean, 5 % and 95 % total EE, and
    the faded mean outage. A point's draws come from ``SeedSequence([seed, crc32 of (reading,
    scheme, x, its seed)])``, so they depend neither on which other points are drawn nor on the
    code version (its evaluation key would change with any edit of the solvers). From a
    :class:`Committed`, the committed draws (``draws`` and ``seed`` as they were made)."""
    if isinstance(runs_dir, Committed):
        return runs_dir.table("fading", reading)
    runs_dir = Path(runs_dir)
    df = load_index(runs_dir, reading)
    rows = []
    for _, r in df[df.figure == figure].iterrows():
        d = runs_dir / "eval" / r.eval_key
        summary = read_record(d / "summary.json")
        scenario = Scenario.from_dict(summary["params"])
        r_min = float(summary["params"]["metrics"]["r_min_bps_hz"])
        t = read_slots_csv(d / "slots.csv")
        which = zlib.crc32(json.dumps([r.reading, r.scheme, r.x, int(r.seed)]).encode())  # the point, not the code
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), which]))
        power = t["p_flight_w"] + t["p_comm_w"]
        mask = served(t["powers_w"])
        out = faded_episode(scenario, t["position"], t["assoc"], t["order"], t["powers_w"], power, draws, rng, r_min)
        ee = out["total_ee"]
        rows.append(
            {
                "reading": r.reading,
                "scheme": r.scheme,
                "x": r.x,
                "seed": r.seed,
                "los_total_ee": r.total_ee,
                "los_outage": float(np.mean(t["rates_bps_hz"][mask] < r_min)),
                "faded_mean_total_ee": float(ee.mean()),
                "faded_p05_total_ee": float(np.quantile(ee, 0.05)),
                "faded_p95_total_ee": float(np.quantile(ee, 0.95)),
                "faded_outage": float(out["outage"].mean()),
                "draws": int(draws),
            }
        )
    return pd.DataFrame(rows)


def near_field_data(runs_dir: str | Path | Committed, reading: str | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The trajectories figure's episodes (every scheme at the default point, seed 0 or the first)
    re-evaluated by the spherical-wave element model (:mod:`aisle.model.near_field`): the same
    positions, associations, orders and powers, under the model's plane-wave gain (the design's
    own numbers), per-element focusing phases and eq. (10)'s plane-wave phases.

    Returns
    -------
    totals : DataFrame
        scheme, and the total EE of each: model_total_ee (the committed one), focus_total_ee,
        plane_total_ee; behind_facade_share, the share of served user-slots with the UAV or the
        user behind the serving IRS's facade (isotropic two-sided elements count them in full).
    slots : DataFrame
        scheme, t, and each slot's EE under the three: ee_model, ee_focus, ee_plane.
    """
    from ..model.near_field import behind_facade, near_field_episode

    if isinstance(runs_dir, Committed):
        return runs_dir.table("near_field", reading), runs_dir.table("near_field", reading, "slots")
    runs_dir = Path(runs_dir)
    df = load_index(runs_dir, reading)
    df = df[df.figure == "trajectories"].sort_values("seed").drop_duplicates("scheme")
    totals, slots = [], []
    for r in df.itertuples():
        d = runs_dir / "eval" / r.eval_key
        scenario = Scenario.from_dict(read_record(d / "summary.json")["params"])
        t = read_slots_csv(d / "slots.csv")
        ee = near_field_episode(
            scenario, t["position"], t["assoc"], t["order"], t["powers_w"], t["p_flight_w"] + t["p_comm_w"]
        )
        mask = served(t["powers_w"])  # the user-slots the design serves
        behind = behind_facade(scenario, t["position"], t["assoc"])[mask].mean() if mask.any() else 0.0
        totals.append(
            {
                "scheme": r.scheme,
                **{f"{k}_total_ee": float(v.sum()) for k, v in ee.items()},
                "behind_facade_share": float(behind),
            }
        )
        slots += [
            {"scheme": r.scheme, "t": k, **{f"ee_{n}": float(v[k]) for n, v in ee.items()}} for k in range(len(t["ee"]))
        ]
    return pd.DataFrame(totals), pd.DataFrame(slots)


#: Panels of a sweep figure: column and axis label.
SWEEP_PANELS = {
    "total_ee": "total EE (bit/J/Hz)",
    "avg_effective_throughput": "average effective throughput (bit/s/Hz)",
    "vs_upper_bound": "total EE / the upper bound's",
}
#: the columns of every sweep's metrics JSON
SWEEP_METRICS = ("total_ee", "avg_effective_throughput")


def sweep_outputs(
    runs_dir: str | Path,
    figure: str,
    out_dir: str | Path | None,
    panels=("total_ee",),
    reading: str | None = None,
) -> pd.DataFrame:
    """A sweep figure end to end (Figs. 5-9): its data, one panel per column of ``panels`` against
    the sweep's x, and metrics for total EE and effective throughput; written by
    :func:`write_outputs`. Returns the tidy table."""
    df = sweep_data(runs_dir, figure, reading)
    fig = plots.sweep_figure(
        df, X_LABEL[figure], tuple((c, SWEEP_PANELS[c]) for c in panels), x_format=X_FORMAT.get(figure)
    )
    metrics = {c: figure_metrics(df, c) for c in SWEEP_METRICS}
    reading = df.reading.iloc[0] if len(df) else reading
    write_outputs(out_dir, figure, fig, df, metrics, reading=reading, profile=store_profile(runs_dir))
    return df


def sweep_table(df: pd.DataFrame, value: str = "total_ee") -> pd.DataFrame:
    """A sweep's table as its plot draws it: each scheme's mean ``value`` at each x over the seeds
    every x has (:func:`aisle.analysis.plots.common_seeds`: the line), then the point with the most
    training seeds (the default point, the same x for every scheme) as its own columns: its x,
    each scheme's mean, min and max over its seeds there and their count (the error bar)."""
    line = plots.common_seeds(df).pivot_table(index="scheme", columns="x_label", values=value, sort=False)
    x = df.groupby("x_label", sort=False).seed.nunique().idxmax()  # one point for every scheme
    rows = {}
    for scheme, g in df[df.x_label == x].groupby("scheme", sort=False):
        v = g[value]
        rows[scheme] = {"spread at": x, "mean": v.mean(), "min": v.min(), "max": v.max(), "seeds": len(v)}
    spread = pd.DataFrame.from_dict(rows, orient="index")
    spread.columns = pd.MultiIndex.from_product([["default point"], spread.columns])
    line.columns = pd.MultiIndex.from_product([["seeds every point has"], line.columns])
    return line.join(spread)


def figure_metrics(df: pd.DataFrame, value: str = "total_ee") -> dict:
    """Headline numbers of a sweep: every scheme's mean ``value`` at every x over the seeds every
    x has (:func:`aisle.analysis.plots.common_seeds`)."""
    out = {}
    for (scheme, xl), g in plots.common_seeds(df).groupby(["scheme", "x_label"], sort=False):
        out.setdefault(scheme, {})[xl] = float(g[value].mean())
    return out


def write_outputs(
    out_dir: str | Path | None,
    name: str,
    fig,
    table: pd.DataFrame,
    metrics: dict,
    tables: dict | None = None,
    reading: str | None = None,
    profile: str | None = None,
) -> list[Path]:
    """``<out_dir>/<name>.png``, ``.pdf``, ``.csv`` (every number plotted, tidy) and ``.json``
    (the headline numbers: DVC metrics), and ``<name>_<key>.csv`` for each of ``tables`` (a
    figure's second table). Nothing when ``out_dir`` is None (an interactive run: the notebook
    only shows its figure). The ``profile`` (whose runs: :func:`store_profile`) and the
    ``reading`` are written in the figure's corner and in the PNG's and PDF's Title, e.g.
    ``fig7_power, quick profile, reading free-space``."""
    stamp = [f"{profile} profile"] if profile else []
    stamp += [f"reading {reading}"] if reading else []
    if stamp:
        stamp_figure(fig, ", ".join(stamp))
    if out_dir is None:
        return []
    require(f"the figure {name}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / f"{name}.{ext}" for ext in ("png", "pdf", "csv", "json")]
    save_figure(fig, paths[0], ", ".join([name, *stamp]), table, paths[2])
    paths[3].write_text(json.dumps(metrics, indent=2, sort_keys=True, default=float) + "\n")
    for key, t in (tables or {}).items():
        paths.append(out_dir / f"{name}_{key}.csv")
        t.to_csv(paths[-1], index=False)
    return paths
