"""Figures of the workbook. Plotting only: the numbers come from the model modules."""

from __future__ import annotations

import numpy as np

from ..config import Scenario
from ..model.decide import argmax_tied
from ..model.energy import flight_power, min_power_speed
from .maps import AltitudeMap
from .style import SCHEME_LABEL, legend_outside, notes_below, scheme_style, short_label, sweep_notes

__all__ = [
    "scenario_figure",
    "slot_solvers_figure",
    "trajectories_figure",
    "fig4_figure",
    "sweep_figure",
    "qos_figure",
    "calibration_figure",
    "fading_figure",
    "layouts_figure",
    "settling_figure",
]


def _draw_sites(ax, scenario: Scenario, labels: bool = False, irs_altitude: bool = False) -> None:
    """Users, IRSs and the UAV start on an area map; with ``labels`` each user and IRS named
    (``irs_altitude``: the IRS's height in its label)."""
    ax.scatter(
        scenario.users_xyz[:, 0],
        scenario.users_xyz[:, 1],
        marker="o",
        c="tab:blue",
        edgecolors="k",
        label="users",
        zorder=3,
    )
    ax.scatter(
        scenario.irs_xyz[:, 0],
        scenario.irs_xyz[:, 1],
        marker="X",
        s=90,
        c="tab:red",
        edgecolors="k",
        label="IRSs",
        zorder=3,
    )
    ax.scatter(
        [scenario.start_xyz[0]],
        [scenario.start_xyz[1]],
        marker="^",
        s=90,
        c="tab:green",
        edgecolors="k",
        label="UAV start",
        zorder=3,
    )
    if not labels:
        return
    for i, u in enumerate(scenario.users_xyz):
        ax.annotate(f"user {i}", u[:2], textcoords="offset points", xytext=(5, 5))
    for s, r in enumerate(scenario.irs_xyz):
        ax.annotate(
            f"IRS {s} ({r[2]:g} m)" if irs_altitude else f"IRS {s}",
            r[:2],
            textcoords="offset points",
            xytext=(6, 6) if irs_altitude else (6, -12),
        )


def scenario_figure(scenario: Scenario, amap: AltitudeMap, speeds_mps: np.ndarray | None = None):
    """Four panels: the area map, the best-association sum rate and IRS gain share over UAV
    positions at one altitude, and the flight power of both energy models.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if speeds_mps is None:
        speeds_mps = np.linspace(0.0, scenario.v_max_mps * 1.5, 301)
    fig, axes = plt.subplots(2, 2, figsize=(11.5, 9.5), constrained_layout=True)
    ax = axes[0, 0]
    _draw_sites(ax, scenario, labels=True, irs_altitude=True)
    ax.set(
        xlim=(-10, scenario.area_m[0] + 10),
        ylim=(-10, scenario.area_m[1] + 10),
        xlabel="x (m)",
        ylabel="y (m)",
        title="Area",
        aspect="equal",
    )

    extent = (0.0, scenario.area_m[0], 0.0, scenario.area_m[1])
    z = amap.positions[0, 0, 2]
    for ax, data, label, title in (
        (axes[0, 1], amap.sum_rate, "sum rate (bit/s/Hz)", f"Best-association sum rate, equal powers, z = {z:g} m"),
        (
            axes[1, 0],
            amap.irs_share,
            "IRS paths' share of the channel power gain $|Q|^2$",
            f"IRS share of the gain (best association), z = {z:g} m",
        ),
    ):
        im = ax.imshow(data, origin="lower", extent=extent, cmap="viridis", aspect="equal")
        fig.colorbar(im, ax=ax, label=label, shrink=0.85)
        _draw_sites(ax, scenario)
        ax.set(xlabel="x (m)", ylabel="y (m)", title=title)

    ax = axes[1, 1]
    v = np.column_stack([speeds_mps, np.zeros_like(speeds_mps)])
    for model, style in (("paper", "-"), ("exact", "--")):
        label = f"paper's flight power, eq. (15), speed floor {scenario.v_min_mps:g} m/s"
        if model == "exact":
            label = "exact flight power (Zeng et al. 2019)"
        ax.plot(speeds_mps, flight_power(scenario, v, model), style, label=label)
        v_star = min_power_speed(scenario, model)
        p_star = flight_power(scenario, np.array([v_star, 0.0]), model)
        ax.plot([v_star], p_star, "o", color="k", ms=4, label="minimum-power speed")
    ax.axvline(scenario.v_max_mps, color="gray", lw=0.8, ls=":", label="V_max")
    ax.set(xlabel="horizontal speed (m/s)", ylabel="flight power (W)", title="Flight power", ylim=(100, None))
    legend_outside(fig, axes)
    return fig


def slot_solvers_figure(traces: dict, p3_run, p3_exact, sweep, p2_gaps, p3_gaps):
    """Four panels: P2's EE per convex step against the dense-search optimum (per energy model);
    the penalty SCA's objective per step against the exact P3 optimum; the sum rate against the
    rate floor; and the oracle gaps over random states.

    Parameters
    ----------
    traces : dict model -> output of :func:`aisle.analysis.studies.p2_trace`
    p3_run, p3_exact : P3Result
    sweep : DataFrame from :func:`aisle.analysis.studies.min_rate_sweep`
    p2_gaps, p3_gaps : DataFrames from :func:`aisle.analysis.studies.p2_gap_study` / ``p3_gap_study``
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5), constrained_layout=True)
    ax = axes[0, 0]
    for (model, tr), color in zip(traces.items(), ("tab:blue", "tab:orange"), strict=False):
        h = tr["history"]
        ax.plot(np.arange(len(h)), h * 1e3, "o-", color=color, ms=3, label=f"P2, {model} energy model")
        ax.axhline(tr["dense_ee"] * 1e3, color=color, ls="--", lw=1, label=f"dense search, {model} energy model")
    ax.set(
        xlabel="convex step (Dinkelbach + SCA)",
        ylabel="slot EE ($10^{-3}$ bit/J/Hz)",
        title="P2 climbs to the dense-search optimum",
    )
    ax.legend(fontsize=7, loc="lower right")

    ax = axes[0, 1]
    h = np.array(p3_run.history) / np.log(2)
    z = np.array(p3_run.history_zeta)
    steps = np.arange(len(h))
    for k, zz in enumerate(dict.fromkeys(z)):  # one segment per penalty level
        sel = z == zz
        ax.plot(
            steps[sel],
            h[sel],
            "o-",
            ms=3,
            color=plt.cm.viridis(k / max(1, len(set(z)) - 1 or 1)),
            label=f"penalised objective, ζ = {zz:g}",
        )
    ax.axhline(p3_exact.sum_rate, color="0.6", ls="-", lw=3.5, label="exact optimum (every order)", zorder=1)
    ax.axhline(p3_run.sum_rate, color="tab:red", ls="--", lw=1.2, label="penalty SCA's result (its sum rate)")
    ax.set(
        xlabel="convex step (each penalty level restarts its objective)",
        ylabel="sum rate (bit/s/Hz)",
        title="P3: penalty SCA from the paper's initial point",
    )
    from matplotlib.ticker import MaxNLocator

    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.legend(fontsize=7, loc="lower right")

    ax = axes[1, 0]
    names = {"exact": "exact optimum", "penalty_sca": "penalty SCA (the paper's P3)"}
    for method, kw in (
        ("exact", dict(color="0.6", ls="-", lw=3.5, zorder=1)),
        ("penalty_sca", dict(color="tab:blue", ls="--", marker="o", ms=4, lw=1.2)),
    ):
        d = sweep[sweep.method == method]
        ok = d[d.floor_met]
        ax.plot(ok.min_rate, ok.sum_rate, label=f"{names.get(method, method)}, floor met", **kw)
        bad = d[~d.floor_met]
        if method == "exact" and len(bad):
            ax.plot(
                bad.min_rate,
                bad.sum_rate,
                "rx",
                ms=8,
                ls="none",
                label="no split meets the floor: reported, best split without it",
            )
    ax.set(
        xlabel="rate floor R_min per user (bit/s/Hz)",
        ylabel="sum rate (bit/s/Hz)",
        title="What a per-user rate floor costs",
    )
    ax.legend(fontsize=7, loc="center right")

    ax = axes[1, 1]
    floor = 1e-10
    bins = np.logspace(-10, -1, 28)
    ax.hist(
        np.maximum(p3_gaps.gap, floor), bins=bins, alpha=0.7, label=f"P3 SCA vs exact ({len(p3_gaps)} gain vectors)"
    )
    ax.hist(np.maximum(p2_gaps.gap, floor), bins=bins, alpha=0.7, label=f"P2 vs dense search ({len(p2_gaps)} states)")
    ax.set(
        xscale="log",
        xlabel="relative gap (values below 1e-10 shown at 1e-10)",
        ylabel="count",
        title="Gaps to the oracles",
    )
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.legend(fontsize=7)
    return fig


def trajectories_figure(scenario: Scenario, episodes: dict, title: str = ""):
    """Each scheme's path on the area map with users and IRSs, its altitude, the user it serves
    (the one with the highest rate) and its slot EE against time; one legend below the panels.

    Parameters
    ----------
    scenario : Scenario
    episodes : dict of scheme name (``aisle.schemes.SCHEMES``) -> Episode
    title : str

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(12, 9.5), constrained_layout=True)
    ax = axes[0, 0]
    _draw_sites(ax, scenario, labels=True)
    shift = 0.25 / max(1, len(episodes))
    for k, (name, ep) in enumerate(episodes.items()):
        st = scheme_style(name)
        kw = {k: st[k] for k in ("color", "ls", "lw")}  # the scheme's line; its marker only at the end
        label = f"{st['label']}: {ep.total_ee:.3f} bit/J/Hz"
        p = ep.positions
        ax.plot(p[:, 0], p[:, 1], label=label, **kw)
        ax.plot(p[-1, 0], p[-1, 1], ls="none", marker=st["marker"], color=st["color"], ms=7)
        t = np.arange(1, ep.slots + 1)
        axes[0, 1].plot(t, ep.positions[1:, 2], label=label, **kw)
        served = np.array([argmax_tied(r) for r in ep.rates_bps_hz])  # rates within the tie band: the first user
        axes[1, 0].step(t, served + (k - (len(episodes) - 1) / 2) * shift, where="post", label=label, **kw)
        axes[1, 1].plot(t, ep.ee, label=label, **kw)
    ax.set(
        xlim=(-10, scenario.area_m[0] + 10),
        ylim=(-10, scenario.area_m[1] + 10),
        xlabel="x (m)",
        ylabel="y (m)",
        title="Paths (marker: last position)",
        aspect="equal",
    )
    axes[0, 1].set(
        xlabel="slot", ylabel="altitude (m)", title="Altitude", ylim=(scenario.z_min_m - 5, scenario.z_max_m + 5)
    )
    axes[1, 0].set(
        xlabel="slot",
        ylabel="user",
        title="Served user (highest rate; schemes offset apart)",
        yticks=range(scenario.n_users),
        ylim=(-0.5, scenario.n_users - 0.5),
    )
    axes[1, 1].set(xlabel="slot", ylabel="slot EE (bit/J/Hz)", title="Slot energy efficiency")
    legend_outside(fig, axes, ncol=3)
    if title:
        fig.suptitle(title)
    return fig


def common_seeds(df, x: str = "x_label"):
    """The rows of the seeds every sweep value of a scheme has (``default_seeds`` give the default
    point more): lines, metrics and claims compare points on the same seeds, the spread shows the
    rest."""
    if df.empty or "seed" not in df:
        return df
    keep = []
    for _, g in df.groupby("scheme", sort=False):
        seeds = set.intersection(*(set(s) for _, s in g.groupby(x, sort=False).seed))
        keep.append(g[g.seed.isin(seeds)])
    return df.loc[sorted(i for part in keep for i in part.index)] if keep else df


def fig4_figure(curves, points, line: str = "upper_bound"):
    """Fig. 4: (a-e) total EE per training episode at each dataset size, the line scheme's total EE
    as a horizontal line; (f) the training episodes until it settled (:func:`aisle.learning.log.time_to_converge`)
    against the dataset size (hollow: never settled, drawn at the whole training). The paper's
    panel is wall time; ours counts episodes, which a rerun reproduces (docs/benchmarks.md has the
    wall times)."""
    import matplotlib.pyplot as plt

    sizes = sorted(curves.expert_pairs.unique())
    n = len(sizes) + 1
    cols = 3
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), constrained_layout=True, squeeze=False)
    axes = axes.ravel()
    line_ee = points[points.scheme == line].total_ee.mean() if (points.scheme == line).any() else None
    for k, size in enumerate(sizes):
        ax = axes[k]
        for scheme, g in curves[curves.expert_pairs == size].groupby("scheme", sort=False):
            seeds = g.seed.nunique()
            g = g.groupby("episode").total_ee
            st = scheme_style(scheme)
            ax.plot(g.mean().index, g.mean().values, color=st["color"], lw=1.1, label=st["label"])
            if seeds > 1:  # the band: min to max over the training seeds
                ax.fill_between(g.min().index, g.min().values, g.max().values, color=st["color"], alpha=0.18, lw=0)
                ax.set_title(f"({chr(97 + k)}) {size} expert pairs, {seeds} seeds (band: min-max)", fontsize=9)
        if line_ee is not None:
            ax.axhline(line_ee, color="k", ls="--", lw=1.0, label=SCHEME_LABEL.get(line, line))
        if not ax.get_title():
            ax.set_title(f"({chr(97 + k)}) {size} expert pairs")
        ax.set(xlabel="training episode", ylabel="total EE (bit/J/Hz)")
    ax = axes[len(sizes)]
    for scheme, g in points[points.expert_pairs.notna()].groupby("scheme", sort=False):
        g = g.astype({"converge_episode": float}).groupby("expert_pairs")
        g = g.agg(conv=("converge_episode", "mean"), episodes=("training_episodes", "mean"))
        st = scheme_style(scheme)
        conv = g.conv.to_numpy(float)
        ax.plot(g.index, conv, **st)
        miss = np.isnan(conv)
        if miss.any():  # never settled: drawn hollow at the whole training
            ax.plot(
                g.index[miss],
                g.episodes.to_numpy(float)[miss],
                ls="none",
                marker=st["marker"],
                mfc="none",
                color=st["color"],
            )
    ax.plot([], [], ls="none", marker="o", mfc="none", color="0.4", label="never settled (all episodes)")
    ax.set(
        title=f"({chr(97 + len(sizes))}) episodes to converge",
        xlabel="expert dataset size (pairs)",
        ylabel="training episodes",
    )
    from matplotlib.ticker import MaxNLocator

    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    for ax in axes[n:]:
        ax.set_visible(False)
    legend_outside(fig, axes[:n])
    return fig


def sweep_figure(df, x_label: str, panels=(("total_ee", "total EE (bit/J/Hz)"),), title: str = ""):
    """Each scheme's mean (over seeds) of each panel's column against the sweep value; a
    categorical sweep (starts) is drawn as grouped bars. The legend sits beside the panels; under
    them, what the lines cannot show (:func:`aisle.analysis.style.sweep_notes`, for the first
    panel) and what the error bars mean."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(
        1, len(panels), figsize=(5.6 * len(panels) + 2.2, 4.4), constrained_layout=True, squeeze=False
    )
    categorical = bool(df.x.map(lambda v: isinstance(v, (list, tuple))).any())
    labels = list(dict.fromkeys(df.x_label))
    schemes = list(dict.fromkeys(df.scheme))
    key = "x_label" if categorical else "x"
    means = {}
    for ax, (col, ylabel) in zip(axes.ravel(), panels, strict=False):
        width = 0.8 / max(1, len(schemes))
        for k, scheme in enumerate(schemes):
            grp = df[df.scheme == scheme].groupby(key, sort=False)[col]
            lo, hi, n = grp.min(), grp.max(), grp.count()
            g = common_seeds(df[df.scheme == scheme]).groupby(key, sort=False)[col].mean()
            if categorical:
                lo, hi, n, g = (v.reindex(labels) for v in (lo, hi, n, g))
                pos = np.arange(len(labels)) + (k - (len(schemes) - 1) / 2) * width
                st = scheme_style(scheme, line=False)
                ax.bar(pos, g.values, width, color=st["color"], label=st["label"])
            else:
                g = g.sort_index()
                lo, hi, n = lo.reindex(g.index), hi.reindex(g.index), n.reindex(g.index)
                pos = g.index.astype(float).to_numpy()
                st = scheme_style(scheme)
                ax.plot(pos, g.values, **st)
            if col == panels[0][0]:
                means[scheme] = g.astype(float)
            many = (n > 1).to_numpy()
            if many.any():  # min to max over the training seeds (the default point)
                err = np.vstack([(g - lo).to_numpy()[many], (hi - g).to_numpy()[many]])
                ecolor = "k" if categorical else st["color"]
                ax.errorbar(pos[many], g.to_numpy()[many], yerr=err, fmt="none", ecolor=ecolor, capsize=3, lw=0.9)
        if categorical:
            ax.set_xticks(np.arange(len(labels)), labels)
        ax.set(xlabel=x_label, ylabel=ylabel)
        ax.grid(alpha=0.3)
    legend_outside(fig, axes, where="right")
    if title:
        fig.suptitle(title)
    import pandas as pd

    notes = sweep_notes(pd.DataFrame(means)) if means else []
    seeds = int(df.groupby(["scheme", "x_label"]).seed.nunique().max()) if len(df) else 1
    if seeds > 1:
        notes.append(
            f"{'bars' if categorical else 'lines'}: the seeds every point has; "
            f"error bars: min to max over {seeds} training seeds"
        )
    notes_below(fig, notes)
    return fig


def qos_figure(df):
    """What a rate floor costs: total EE, the weakest user's mean rate and the share of slots in which
    every user gets the floor, against the floor."""
    import matplotlib.pyplot as plt

    cols = ["total_ee", "weakest_user_mean_rate", "slots_floor_met"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2), constrained_layout=True)
    for scheme, g in df.groupby("scheme", sort=False):
        g = g.groupby("min_rate_bps_hz")[cols].mean()
        st = scheme_style(scheme)
        for ax, c in zip(axes, cols, strict=False):
            ax.plot(g.index, g[c], **st)
    floors = np.sort(df.min_rate_bps_hz.unique())
    axes[1].plot(floors, floors, "k:", lw=1, label="the floor")
    axes[0].set(xlabel="rate floor per user (bit/s/Hz)", ylabel="total EE (bit/J/Hz)", title="Total EE")
    axes[1].set(
        xlabel="rate floor per user (bit/s/Hz)", ylabel="mean rate (bit/s/Hz)", title="Weakest user's mean rate"
    )
    axes[2].set(
        xlabel="rate floor per user (bit/s/Hz)",
        ylabel="share of slots",
        ylim=(-0.03, 1.03),
        title="Slots in which every user gets the floor",
    )
    for ax in axes:
        ax.xaxis.set_major_locator(plt.MaxNLocator(5))
        ax.grid(alpha=0.3)
    legend_outside(fig, axes)
    return fig


def calibration_figure(claims, trap, paper: dict, readings: dict | None = None):
    """The calibration study: per claim, the upper bound's number against β (a line per σ² and
    Z_min, the paper's number dashed), the distance of every cell, and the trap's ratio over β x
    elements. ``claims``: one row per cell (beta, noise_dbm, z_min_m, a column per claim,
    distance); ``trap``: beta, elements, ratio; ``paper``: claim -> the paper's number;
    ``readings``: name -> beta, marked on the distance panel."""
    import matplotlib.pyplot as plt

    panels = [
        ("distance", "distance to the paper (RMS relative error)", None),
        ("power_gain_pct", "EE gain, first to last p_max (%)", "power_gain_pct"),
        ("elements_gain_pct", "EE gain, 100² to 250² elements (%)", "elements_gain_pct"),
        ("settled_slot_ee", "settled slot EE (bit/J/Hz)", "settled_slot_ee"),
        ("throughput_step_first", "throughput step 50² → 100² (bit/s/Hz)", "throughput_step_first"),
    ]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.4), constrained_layout=True)
    cells = claims.groupby(["noise_dbm", "z_min_m"], sort=True)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, (col, label, ref) in zip(axes.ravel(), panels, strict=False):
        if col not in claims:
            ax.set_visible(False)
            continue
        for k, ((noise, zmin), g) in enumerate(cells):
            g = g.sort_values("beta")
            ax.plot(g.beta, g[col], "o-", color=colors[k % len(colors)], label=f"σ² {noise:g} dBm, Z_min {zmin:g} m")
        if ref is not None:
            ax.axhline(paper[ref], color="k", ls="--", lw=1, label="the paper")
        ax.set(xscale="log", xlabel="β (path gain at 1 m)", ylabel=label)
        if col in ("distance", "settled_slot_ee"):
            ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
    for name, beta in (readings or {}).items():
        axes[0, 0].axvline(beta, color="0.5", lw=0.8, ls=":")
        axes[0, 0].annotate(name, (beta, 1.0), xycoords=("data", "axes fraction"), rotation=90, va="top", fontsize=7)
    legend_outside(fig, axes[0, 0])
    ax = axes[1, 2]
    if len(trap):
        pivot = trap.pivot_table(index="elements", columns="beta", values="ratio", aggfunc="mean").sort_index()
        im = ax.imshow(pivot.values, origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(pivot.columns)), [f"{b:.1e}" for b in pivot.columns], fontsize=7)
        ax.set_yticks(range(len(pivot.index)), [f"{e}²" for e in pivot.index])
        for (i, j), v in np.ndenumerate(pivot.values):
            ax.text(j, i, f"{v:.2f}", ha="center", va="center", color="w", fontsize=8)
        fig.colorbar(im, ax=ax, label="planned / upper bound")
        ax.set(
            xlabel="β (path gain at 1 m)",
            ylabel="elements (J_b = J_I)",
            title="the trap: whole-trajectory plan over per-slot greedy",
        )
    else:
        ax.set_visible(False)
    return fig


def fading_figure(df, x_label: str = "reflecting elements (J_b = J_I)"):
    """Each scheme's designed episode under Rician NLoS draws against the sweep value: total EE
    (the faded mean with its 5-95 % band; the LoS design dotted) and the share of user-slots below
    R_min (faded, and the design's dotted)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11.2, 4.2), constrained_layout=True)
    for scheme, g in df.groupby("scheme", sort=False):
        g = g.groupby("x").mean(numeric_only=True).sort_index()
        st = scheme_style(scheme)
        x = g.index.astype(float)
        axes[0].plot(x, g.faded_mean_total_ee, **st)
        axes[0].fill_between(x, g.faded_p05_total_ee, g.faded_p95_total_ee, color=st["color"], alpha=0.15, lw=0)
        axes[0].plot(x, g.los_total_ee, color=st["color"], ls=":", lw=1.0)
        axes[1].plot(x, g.faded_outage, **st)
        axes[1].plot(x, g.los_outage, color=st["color"], ls=":", lw=1.0)
    axes[0].set(xlabel=x_label, ylabel="total EE (bit/J/Hz)", title="Rician draws: mean, 5-95 % (LoS design dotted)")
    axes[1].set(xlabel=x_label, ylabel="share of served user-slots below R_min", ylim=(-0.03, 1.03), title="Outage")
    for ax in axes:
        ax.grid(alpha=0.3)
    legend_outside(fig, axes)
    return fig


def layouts_figure(df, reference: str = "planned"):
    """Each scheme's total EE over the user layouts (a point per layout, the median marked), and
    its ratio to ``reference`` at the same layout. ``df``: scheme, x (users seed), total_ee."""
    import matplotlib.pyplot as plt

    ee = df.groupby(["x", "scheme"]).total_ee.mean().unstack("scheme")
    schemes = [s for s in dict.fromkeys(df.scheme) if s in ee]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    for k, scheme in enumerate(schemes):
        st = scheme_style(scheme)
        vals = ee[scheme].dropna()
        axes[0].plot(np.full(len(vals), k), vals.values, ls="none", marker=st["marker"], color=st["color"], alpha=0.7)
        axes[0].plot([k - 0.3, k + 0.3], [vals.median()] * 2, color="k", lw=1.5)
        if reference in ee:
            ratio = (ee[scheme] / ee[reference]).dropna()
            axes[1].plot(
                np.full(len(ratio), k), ratio.values, ls="none", marker=st["marker"], color=st["color"], alpha=0.7
            )
            axes[1].plot([k - 0.3, k + 0.3], [ratio.median()] * 2, color="k", lw=1.5)
    for ax in axes:
        ax.set_xticks(range(len(schemes)), [short_label(s) for s in schemes], rotation=30, ha="right")
        ax.grid(alpha=0.3, axis="y")
    axes[0].set(ylabel="total EE (bit/J/Hz)", title=f"the default point over {len(ee)} user layouts (bar: median)")
    axes[1].axhline(1.0, color="0.4", lw=0.8, ls="--")
    axes[1].set(ylabel=f"total EE / {reference}'s at the same layout", title=f"against {reference}")
    return fig


def settling_figure(curves, points, fixed_episodes: int):
    """Trained schemes until they settle: (a) each scheme's greedy evaluations during training
    (markers on a line; the rule judges these) over its training curve (thin, the exploring
    policy's), under the cap (the fixed count dotted, a large marker where each stopped); (b) the
    greedy evaluation's total EE after the fixed count and after settling, side by side (hatched:
    the training had not settled). ``curves`` and ``points`` as
    :func:`aisle.experiments.figures.settling_data` returns them."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6), constrained_layout=True)
    ax = axes[0]
    schemes = list(dict.fromkeys(points.scheme))
    for scheme in schemes:
        st = scheme_style(scheme, line=False)
        c = curves[(curves.scheme == scheme) & (curves.run == "settled")]
        for _seed, g in c.groupby("seed"):
            ax.plot(g.episode, g.total_ee, color=st["color"], lw=0.6, alpha=0.35)
            e = g[np.isfinite(g.greedy_ee)]
            ax.plot(e.episode, e.greedy_ee, color=st["color"], lw=1.2, marker=st["marker"], ms=3, label=st["label"])
            ax.plot(g.episode.iloc[-1], g.total_ee.iloc[-1], ls="none", marker=st["marker"], color=st["color"], ms=7)
    ax.axvline(fixed_episodes - 1, color="0.4", ls=":", lw=1.0, label=f"the figures' fixed count ({fixed_episodes})")
    ax.set(
        xlabel="training episode",
        ylabel="total EE (bit/J/Hz)",
        title="(a) greedy evaluations (markers) over the training curve (thin)",
    )
    ax.grid(alpha=0.3)
    ax = axes[1]
    width = 0.38
    for k, scheme in enumerate(schemes):
        st = scheme_style(scheme, line=False)
        for j, run in enumerate(("fixed", "settled")):
            g = points[(points.scheme == scheme) & (points.run == run)]
            if g.empty:
                continue
            ok = bool(g.settled.all())
            pos = k + (j - 0.5) * width
            filled = run == "settled"
            ax.bar(
                pos,
                g.total_ee.mean(),
                width,
                color=st["color"] if filled else "none",
                edgecolor=("0.15" if filled else st["color"]) if not ok else st["color"],
                hatch=None if ok else "//",
                lw=1.2,
            )
            ax.annotate(
                f"{int(g.training_episodes.max())} ep.",
                (pos, g.total_ee.mean()),
                textcoords="offset points",
                xytext=(0, 3),
                ha="center",
                fontsize=7,
            )
    ax.set_xticks(range(len(schemes)), [short_label(s) for s in schemes])
    ax.set(
        ylabel="total EE, greedy evaluation (bit/J/Hz)", title="(b) after the fixed count (open) and settled (filled)"
    )
    ax.grid(alpha=0.3, axis="y")
    from matplotlib.patches import Patch

    key = Patch(facecolor="none", edgecolor="0.3", hatch="//", label="hatched: training not settled at its end")
    legend_outside(fig, axes, where="right", extra=[key])
    return fig


def tuning_figure(runs, table):
    """The tuning search (:mod:`aisle.experiments.tuning`): one panel per learned scheme, each
    configuration's runs (dots: every layout and seed) and their mean (a bar; filled: the winner
    by the rule). ``runs`` as :func:`aisle.experiments.tuning.tuning_data` returns them, ``table``
    as :func:`aisle.experiments.tuning.search_table`."""
    import matplotlib.pyplot as plt

    schemes = list(dict.fromkeys(table.scheme))
    fig, axes = plt.subplots(1, len(schemes), figsize=(3.3 * len(schemes), 4.2), constrained_layout=True, squeeze=False)
    for ax, scheme in zip(axes[0], schemes, strict=True):
        st = scheme_style(scheme, line=False)
        t = table[table.scheme == scheme].sort_values("order")
        r = runs[runs.scheme == scheme]
        for k, row in enumerate(t.itertuples()):
            ax.bar(
                k, row.mean_total_ee, 0.7, color=st["color"] if row.winner else "none", edgecolor=st["color"], lw=1.2
            )
            ee = r[r.config == row.config].total_ee.to_numpy()
            ax.plot(np.full(len(ee), k), ee, ls="none", marker=".", color="0.2", ms=5)
        ax.set_xticks(range(len(t)), list(t.config), rotation=60, ha="right", fontsize=7)
        ax.set(title=short_label(scheme), ylabel="total EE, greedy evaluation (bit/J/Hz)" if ax is axes[0, 0] else None)
        ax.grid(alpha=0.3, axis="y")
    fig.suptitle("Tuning search: each configuration's mean (bar; filled: the winner) and its runs (dots)", fontsize=10)
    return fig
