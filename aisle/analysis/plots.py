"""Figures of the workbook. Plotting only: the numbers come from the model modules."""

from __future__ import annotations

import numpy as np

from ..config import Scenario
from ..model.energy import flight_power, min_power_speed
from .maps import AltitudeMap
from .style import SCHEME_LABEL, legend_outside, notes_below, scheme_style, short_label, sweep_notes

#: One colour per user where users are told apart (served-user panels): none of the schemes'.
USER_COLOURS = ("#332288", "#DDCC77", "#CC6677", "#88CCEE", "#AA4499", "#44AA99", "#882255", "#999933")

__all__ = [
    "scenario_figure",
    "slot_solvers_figure",
    "trajectories_figure",
    "fig4_figure",
    "sweep_figure",
    "qos_figure",
    "calibration_figure",
    "fading_figure",
    "near_field_figure",
    "layouts_figure",
    "settling_figure",
    "scale_figure",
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
        c="white",  # neutral: no scheme's colour (TDQ's is green)
        edgecolors="k",
        label="UAV start",
        zorder=3,
    )
    if not labels:
        return
    for i, u in enumerate(scenario.users_xyz):
        ax.annotate(f"user {i}", u[:2], **_label_place(u[:2], scenario.area_m, up=True))
    for s, r in enumerate(scenario.irs_xyz):
        ax.annotate(
            f"IRS {s} ({r[2]:g} m)" if irs_altitude else f"IRS {s}",
            r[:2],
            **_label_place(r[:2], scenario.area_m, up=irs_altitude),
        )


def _label_place(xy, area_m, up: bool) -> dict:
    """Where a site's label goes: beside it (above with ``up``, else below), turned inward near
    an edge of the area so that it crosses no spine."""
    (x, y), (w, h) = xy, area_m
    up = up if 0.1 * h < y < 0.9 * h else y <= 0.1 * h  # near the bottom: above; near the top: below
    right = x < 0.85 * w
    return dict(
        textcoords="offset points",
        xytext=(6 if right else -6, 6 if up else -12),
        ha="left" if right else "right",
        bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.7),
        zorder=6,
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
        xlabel="rate floor per user (bit/s/Hz)",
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


def trajectories_figure(scenario: Scenario, table, totals: dict, title: str = ""):
    """Each scheme's path on the area map with users and IRSs (the area's edge dotted, a margin
    outside it), its altitude, the user it serves in each slot (the one with the highest rate: a
    row per scheme, a colour per user) and its slot EE against time; one legend below the panels.

    Parameters
    ----------
    scenario : Scenario
        The layout; every path starts at its ``start_xyz``.
    table : DataFrame
        One row per scheme and slot (:func:`aisle.experiments.figures.episode_table`): scheme, t,
        the position after the slot x, y, z (m), served_user, ee (bit/J/Hz).
    totals : dict of scheme name -> total EE (bit/J/Hz), written in the legend
    title : str

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    fig, axes = plt.subplots(2, 2, figsize=(12, 9.5), constrained_layout=True)
    ax = axes[0, 0]
    _draw_sites(ax, scenario, labels=True)
    schemes = list(dict.fromkeys(table.scheme))
    slots = int(table.t.max()) + 1 if len(table) else 1
    served = np.full((len(schemes), slots), np.nan)
    for k, name in enumerate(schemes):
        g = table[table.scheme == name].sort_values("t")
        st = scheme_style(name)
        kw = {k: st[k] for k in ("color", "ls", "lw")}  # the scheme's line; its marker only at the end
        label = f"{st['label']}: {totals[name]:.3f} bit/J/Hz"
        p = np.vstack([np.asarray(scenario.start_xyz, float)[None], g[["x", "y", "z"]].to_numpy(float)])
        ax.plot(p[:, 0], p[:, 1], label=label, **kw)
        end = dict(ls="none", marker=st["marker"], color=st["color"], ms=8, mec="k", mew=0.6, zorder=5, clip_on=False)
        ax.plot(p[-1, 0], p[-1, 1], **end)  # over the sites (an end at an IRS stays visible), never clipped
        t = g.t.to_numpy() + 1
        axes[0, 1].plot(t, p[1:, 2], label=label, **kw)
        served[k, g.t.to_numpy()] = g.served_user.to_numpy()
        axes[1, 1].plot(t, g.ee.to_numpy(float), label=label, **kw)
    pad = 0.05 * max(scenario.area_m)  # room for a path along an edge and for the markers on it
    ax.set(
        xlim=(-pad, scenario.area_m[0] + pad),
        ylim=(-pad, scenario.area_m[1] + pad),
        xlabel="x (m)",
        ylabel="y (m)",
        title="Paths (marker: last position)",
        aspect="equal",
    )
    ax.add_patch(
        plt.Rectangle((0, 0), *scenario.area_m, fill=False, ls=":", lw=0.8, ec="0.5", zorder=1)
    )  # the area's edge
    axes[0, 1].set(
        xlabel="slot", ylabel="altitude (m)", title="Altitude", ylim=(scenario.z_min_m - 5, scenario.z_max_m + 5)
    )
    ax = axes[1, 0]  # one row per scheme, one colour per user: who is served in each slot
    palette = USER_COLOURS
    users = ListedColormap([palette[i % len(palette)] for i in range(scenario.n_users)])
    img = ax.imshow(
        np.ma.masked_invalid(served),
        aspect="auto",
        interpolation="nearest",
        cmap=users,
        vmin=-0.5,
        vmax=scenario.n_users - 0.5,
        extent=(0.5, slots + 0.5, len(schemes) - 0.5, -0.5),
    )
    ax.set_yticks(range(len(schemes)), [short_label(n) for n in schemes])
    ax.set(xlabel="slot", title="Served user (the highest rate) in each slot")
    bar = fig.colorbar(img, ax=ax, ticks=range(scenario.n_users), fraction=0.05, pad=0.02)
    bar.ax.set_yticklabels([f"user {i}" for i in range(scenario.n_users)])
    axes[1, 1].set(xlabel="slot", ylabel="slot EE (bit/J/Hz)", title="Slot energy efficiency")
    legend_outside(fig, axes, ncol=3)
    if title:
        fig.suptitle(title)
    return fig


def _shared_seeds(df) -> list[int]:
    """The training seeds every scheme of ``df`` has (what a note may name for all lines)."""
    if df.empty or "seed" not in df:
        return []
    per = [set(int(v) for v in g.seed) for _, g in df.groupby("scheme", sort=False)]
    return sorted(set.intersection(*per)) if per else []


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
    banded = []
    for k, size in enumerate(sizes):
        ax = axes[k]
        if line_ee is not None:  # under the curves: a curve that reaches it stays visible on it
            ax.axhline(line_ee, color="k", ls=(0, (4, 3)), lw=0.9, zorder=1, label=SCHEME_LABEL.get(line, line))
        for scheme, g in curves[curves.expert_pairs == size].groupby("scheme", sort=False):
            seeds = g.seed.nunique()
            g = g.groupby("episode").total_ee
            st = scheme_style(scheme)
            ax.plot(g.mean().index, g.mean().values, color=st["color"], lw=1.1, label=st["label"], zorder=3)
            if seeds > 1:  # the band: min to max over the training seeds
                ax.fill_between(g.min().index, g.min().values, g.max().values, color=st["color"], alpha=0.18, lw=0)
                banded.append((chr(97 + k), seeds))
        ax.set(xlabel="training episode", ylabel="total EE (bit/J/Hz)", title=f"({chr(97 + k)}) {size} expert pairs")
    ax = axes[len(sizes)]
    trained = list(dict.fromkeys(points[points.expert_pairs.notna()].scheme))
    step = 0.012 * (max(sizes) - min(sizes) if len(sizes) > 1 else max(sizes))
    # the seeds every size has, as the figure's JSON and claims.md report (the default size's extra
    # seeds are its band in (a), not a different mean here)
    sized = common_seeds(points[points.expert_pairs.notna()], "expert_pairs")
    shared = _shared_seeds(sized)
    for scheme, g in sized.groupby("scheme", sort=False):
        g = g.astype({"converge_episode": float}).groupby("expert_pairs")
        g = g.agg(conv=("converge_episode", "mean"), episodes=("training_episodes", "mean"))
        st = scheme_style(scheme)
        conv = g.conv.to_numpy(float)
        x = g.index.to_numpy(float) + (trained.index(scheme) - (len(trained) - 1) / 2) * step  # dodged
        ax.plot(x, conv, **st)
        miss = np.isnan(conv)
        if miss.any():  # never settled: drawn hollow at the whole training
            ax.plot(
                x[miss],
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
    legend_outside(fig, axes[:n], where="right")
    notes = [f"({p}): the mean of {n_seeds} training seeds, the band min to max" for p, n_seeds in dict(banded).items()]
    seeds_note = (
        f"training seed{'s' if len(shared) != 1 else ''} {', '.join(map(str, shared))} (the seeds every size has); "
        if shared
        else ""
    )
    notes.append(
        f"({chr(97 + len(sizes))}): {seeds_note}each scheme's markers shifted a little sideways so that none hides "
        "another"
    )
    notes_below(fig, notes)
    return fig


def _x_ticks(ax, x_format: str | None) -> None:
    """Tick labels by ``x_format`` (e.g. ``"{:g}²"`` for elements per side), or matplotlib's."""
    if x_format:
        from matplotlib.ticker import FuncFormatter

        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: x_format.format(v)))


def sweep_figure(
    df, x_label: str, panels=(("total_ee", "total EE (bit/J/Hz)"),), title: str = "", x_format: str | None = None
):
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
                if not categorical:  # side by side, so that each scheme's seed spread stays its own
                    span = float(np.ptp(df.x.astype(float))) or 1.0
                    pos = pos + (k - (len(schemes) - 1) / 2) * 0.006 * span
                ax.errorbar(pos[many], g.to_numpy()[many], yerr=err, fmt="none", ecolor=ecolor, capsize=3, lw=0.9)
        if categorical:
            ax.set_xticks(np.arange(len(labels)), labels)
        else:
            _x_ticks(ax, x_format)
        ax.set(xlabel=x_label, ylabel=ylabel)
        ax.grid(alpha=0.3)
    legend_outside(fig, axes, where="right")
    if title:
        fig.suptitle(title)
    import pandas as pd

    hidden = "their bars are of one height" if categorical else "one line hides the other"
    notes = sweep_notes(pd.DataFrame(means), hidden=hidden) if means else []
    seeds = int(df.groupby(["scheme", "x_label"]).seed.nunique().max()) if len(df) else 1
    if seeds > 1:
        shared = _shared_seeds(common_seeds(df))
        named = f" (training seed{'s' if len(shared) != 1 else ''} {', '.join(map(str, shared))})" if shared else ""
        notes.append(
            f"{'bars' if categorical else 'lines'}: the seeds every point has{named}; "
            f"error bars: min to max over {seeds} training seeds"
        )
    notes_below(fig, notes)
    return fig


def qos_figure(df):
    """What a rate floor costs: total EE, the weakest user's mean rate and the share of slots in which
    every user gets the floor, against the floor. Where every slot of every run meets its floor
    (C11 held throughout) the last panel would be a flat line at 1: a note under the panels says
    so instead."""
    import matplotlib.pyplot as plt

    cols = ["total_ee", "weakest_user_mean_rate", "slots_floor_met"]
    always = bool((df.slots_floor_met == 1.0).all())
    if always:
        cols = cols[:2]
    fig, axes = plt.subplots(1, len(cols), figsize=(5.0 * len(cols), 4.2), constrained_layout=True)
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
    if not always:
        axes[2].set(
            xlabel="rate floor per user (bit/s/Hz)",
            ylabel="share of slots",
            ylim=(-0.03, 1.03),
            title="Slots in which every user gets the floor",
        )
    for ax in axes:
        ax.xaxis.set_major_locator(plt.MaxNLocator(5))
        ax.grid(alpha=0.3)
    legend_outside(fig, axes, where="right")
    notes_below(fig, ["every user gets the floor in every slot of every run (C11 held throughout)"] if always else [])
    return fig


def calibration_figure(claims, trap, paper: dict, readings: dict | None = None, own: tuple | None = None):
    """The calibration study: per claim, the upper bound's number against β (a line per σ² and
    Z_min, the paper's number dashed), the distance of every cell, and the trap's ratio over β x
    elements. ``claims``: one row per cell (beta, noise_dbm, z_min_m, a column per claim,
    distance); ``trap``: beta, elements, ratio; ``paper``: claim -> the paper's number;
    ``readings``: name -> beta, marked on the distance panel; ``own``: the (σ² dBm, Z_min m) the
    readings share (params.yaml's), whose line is drawn bold."""
    import matplotlib.pyplot as plt

    panels = [
        ("distance", "distance to the paper (RMS relative error)", None, "(a) distance to the paper's claims"),
        ("power_gain_pct", "EE gain, first to last p_max (%)", "power_gain_pct", "(b) the power gain"),
        ("elements_gain_pct", "EE gain, 100² to 250² elements (%)", "elements_gain_pct", "(c) the elements gain"),
        ("settled_slot_ee", "settled slot EE (bit/J/Hz)", "settled_slot_ee", "(d) the EE of a settled slot"),
        (
            "throughput_step_first",
            "throughput step 50² → 100² (bit/s/Hz)",
            "throughput_step_first",
            "(e) the first throughput step",
        ),
    ]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.4), constrained_layout=True)
    cells = claims.groupby(["noise_dbm", "z_min_m"], sort=True)
    colors = ["#332288", "#AA4499", "#999933", "#44AA99", "#882255"]  # none of the schemes' colours
    marks = [(0, (1, 1.5)), (0, (5, 2, 1, 2)), (0, (2, 2)), (0, (6, 2))]  # one line style per reading
    for ax, (col, label, ref, title) in zip(axes.ravel(), panels, strict=False):
        if col not in claims:
            ax.set_visible(False)
            continue
        for k, ((noise, zmin), g) in enumerate(cells):
            g = g.sort_values("beta")
            mine = own is not None and (float(noise), float(zmin)) == tuple(map(float, own))
            ax.plot(
                g.beta,
                g[col],
                "o-",
                color=colors[k % len(colors)],
                lw=3.0 if mine else 1.2,
                ms=6 if mine else 4,
                label=f"σ² {noise:g} dBm, Z_min {zmin:g} m" + (" (the readings', bold)" if mine else ""),
            )
        if ref is not None:
            ax.axhline(paper[ref], color="k", ls="--", lw=1, label="the paper's number (dashed)")
            title = f"{title} (paper: {paper[ref]:.3g})"
        for j, (name, beta) in enumerate((readings or {}).items()):  # the readings' β, in the key
            ax.axvline(
                beta, color="0.35", lw=1.0, ls=marks[j % len(marks)], label=f"reading {name}: β = {_pow10(beta)}"
            )
        ax.set(xscale="log", xlabel="β (path gain at 1 m)", ylabel=label, title=title)
        if col in ("distance", "settled_slot_ee"):
            ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
    legend_outside(fig, axes, ncol=4)
    ax = axes[1, 2]
    if len(trap):
        pivot = trap.pivot_table(index="elements", columns="beta", values="ratio", aggfunc="mean").sort_index()
        im = ax.imshow(pivot.values, origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(pivot.columns)), [_pow10(b) for b in pivot.columns])
        ax.set_yticks(range(len(pivot.index)), [f"{e}²" for e in pivot.index])
        middle = (np.nanmin(pivot.values) + np.nanmax(pivot.values)) / 2
        for (i, j), v in np.ndenumerate(pivot.values):  # dark on the colormap's light half
            ax.text(j, i, f"{v:.2f}", ha="center", va="center", color="k" if v > middle else "w", fontsize=8)
        fig.colorbar(im, ax=ax, label="planned / upper bound")
        ax.set(
            xlabel="β (path gain at 1 m)",
            ylabel="elements per IRS (J_b x J_I)",
            title="(f) the trap: whole-trajectory plan over per-slot greedy",
        )
    else:
        ax.set_visible(False)
    return fig


def _pow10(value: float) -> str:
    """``value`` as the log axes write it: 10⁻⁵, or 3.2·10⁻⁴ (mathtext)."""
    exp = int(np.floor(np.log10(value) + 1e-9))
    mant = value / 10.0**exp
    return f"$10^{{{exp}}}$" if abs(mant - 1) < 1e-6 else f"${mant:.2g}\\cdot10^{{{exp}}}$"


def fading_figure(
    df, x_label: str = "elements per IRS, J_b x J_I (J_b = J_I)", r_min_bps_hz: float = 1.0, x_format: str = "{:g}²"
):
    """Each scheme's designed episode under Rician NLoS draws against the sweep value: (a) the
    faded mean total EE; (b) the same over the LoS design's (1: fading costs nothing), with the
    5-95 % band of the draws, on an axis where a band of a few per cent is visible; (c) the share
    of user-slots below R_min, faded (solid) and the design's (dotted). Under the panels, the
    schemes whose lines agree within 1 % (one hides the other)."""
    import matplotlib.pyplot as plt
    import pandas as pd

    fig, axes = plt.subplots(1, 3, figsize=(15.5, 4.4), constrained_layout=True)
    means = {}
    for scheme, g in df.groupby("scheme", sort=False):
        g = g.groupby("x").mean(numeric_only=True).sort_index()
        st = scheme_style(scheme)
        x = g.index.astype(float)
        means[scheme] = g.faded_mean_total_ee
        axes[0].plot(x, g.faded_mean_total_ee, **st)
        axes[1].plot(x, g.faded_mean_total_ee / g.los_total_ee, **st)
        lo, hi = g.faded_p05_total_ee / g.los_total_ee, g.faded_p95_total_ee / g.los_total_ee
        axes[1].fill_between(x, lo, hi, color=st["color"], alpha=0.15, lw=0)
        axes[2].plot(x, g.faded_outage, **st)
        axes[2].plot(x, g.los_outage, color=st["color"], ls=":", lw=1.0)
    axes[0].set(xlabel=x_label, ylabel="total EE (bit/J/Hz)", title="(a) the mean over the Rician draws")
    axes[1].axhline(1.0, color="0.4", lw=0.8)
    axes[1].set(
        xlabel=x_label,
        ylabel="faded total EE / the LoS design's",
        title="(b) faded over LoS: mean, 5-95 % of draws",
    )
    axes[2].set(
        xlabel=x_label,
        ylabel="share of served user-slots",
        ylim=(-0.03, 1.03),
        title=f"(c) below R_min = {r_min_bps_hz:g} bit/s/Hz (dotted: the design)",
    )
    for ax in axes:
        ax.grid(alpha=0.3)
        _x_ticks(ax, x_format)
    legend_outside(fig, axes)
    notes_below(fig, sweep_notes(pd.DataFrame(means), reference="") if means else [])
    return fig


def near_field_figure(totals, slots):
    """The default point's episodes under the spherical-wave element model
    (:func:`aisle.experiments.figures.near_field_data`): (a) each scheme's total EE as designed
    (the plane-wave model, eq. 12), with per-element focusing phases and with eq. (10)'s phases;
    (b) and (c) each slot's EE under eq. (10)'s phases and under focusing over the design's."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6), constrained_layout=True)
    schemes = list(dict.fromkeys(totals.scheme))
    rules = [
        ("model_total_ee", "as designed (plane-wave model, eq. 12)", dict(fill=False)),
        ("focus_total_ee", "spherical waves, focusing phases", dict(alpha=0.55)),
        ("plane_total_ee", "spherical waves, eq. (10)'s phases", dict(alpha=1.0)),
    ]
    width = 0.8 / len(rules)
    ax = axes[0]
    for k, scheme in enumerate(schemes):
        st = scheme_style(scheme, line=False)
        row = totals[totals.scheme == scheme].iloc[0]
        for j, (col, _, kw) in enumerate(rules):
            ax.bar(k + (j - 1) * width, row[col], width, color=st["color"], edgecolor=st["color"], lw=1.2, **kw)
    ax.set_xticks(range(len(schemes)), [short_label(s) for s in schemes], rotation=30, ha="right")
    ax.set(ylabel="total EE (bit/J/Hz)", title="(a) each scheme's episode, three channels")
    ax.grid(alpha=0.3, axis="y")
    for ax, col, title in (
        (axes[1], "ee_plane", "(b) eq. (10)'s phases: slot EE over the design's"),
        (axes[2], "ee_focus", "(c) focusing phases: slot EE over the design's"),
    ):
        for scheme in schemes:
            g = slots[slots.scheme == scheme].sort_values("t")
            ax.plot(g.t + 1, g[col] / g.ee_model, **{**scheme_style(scheme), "marker": None})
        ax.axhline(1.0, color="0.4", lw=0.8)
        ax.set(xlabel="slot", ylabel="ratio", title=title)
        ax.grid(alpha=0.3)
    keys = [
        Patch(facecolor="0.4" if "fill" not in kw else "none", edgecolor="0.3", alpha=kw.get("alpha", 1.0), label=lab)
        for _, lab, kw in rules
    ]
    legend_outside(fig, axes, where="right", extra=keys)
    notes_below(
        fig,
        [
            "each IRS a facade array (normal towards the users' centroid), every element its own path; "
            "positions, associations, orders and powers as designed (docs/model.md, near field)"
        ],
    )
    return fig


def layouts_figure(df, reference: str = "planned", default_x: int | None = None):
    """Each scheme's total EE over the user layouts (a point per layout, spread sideways by layout so
    that equal values stay apart; the median a purple bar; ``default_x``, the figures' default
    layout, ringed), and its ratio to ``reference`` at the same layout. ``df``: scheme, x (users
    seed), total_ee."""
    import matplotlib.pyplot as plt

    ee = df.groupby(["x", "scheme"]).total_ee.mean().unstack("scheme")
    schemes = [s for s in dict.fromkeys(df.scheme) if s in ee]
    offset = {x: (k - (len(ee) - 1) / 2) * 0.5 / max(len(ee), 1) for k, x in enumerate(sorted(ee.index))}
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    columns = [(axes[0], ee)] + ([(axes[1], ee.div(ee[reference], axis=0))] if reference in ee else [])
    for k, scheme in enumerate(schemes):
        st = scheme_style(scheme)
        for ax, table in columns:
            vals = table[scheme].dropna()
            xs = k + np.array([offset[x] for x in vals.index])
            ax.plot(xs, vals.values, ls="none", marker=st["marker"], color=st["color"], alpha=0.7)
            ax.plot([k - 0.32, k + 0.32], [vals.median()] * 2, color="tab:purple", lw=2.0, zorder=3)
            if default_x in vals.index:
                ax.plot(k + offset[default_x], vals[default_x], ls="none", marker="o", ms=11, mfc="none", mec="0.2")
    for ax in axes:
        ax.set_xticks(range(len(schemes)), [short_label(s) for s in schemes], rotation=30, ha="right")
        ax.grid(alpha=0.3, axis="y")
    ring = f"; ring: seed {default_x}, the default" if default_x in ee.index else ""
    axes[0].set(ylabel="total EE (bit/J/Hz)", title=f"over {len(ee)} user layouts (bar: median{ring})")
    axes[1].axhline(1.0, color="0.4", lw=0.8, ls="--")
    axes[1].set(ylabel=f"total EE / {reference}'s at the same layout", title=f"against {reference}")
    return fig


def settling_figure(curves, points, fixed_episodes: int):
    """Trained schemes until they settle: one panel per scheme (top row, a shared y-axis), its
    greedy evaluations during training (markers on a line; the rule judges these) over its
    training curve (thin, the exploring policy's), under the cap (the fixed count dotted, a large
    marker where it stopped); below, the greedy evaluation's total EE after the fixed count and
    after settling, side by side (hatched: the training had not settled), the episodes of each
    under the pair. ``curves`` and ``points`` as
    :func:`aisle.experiments.figures.settling_data` returns them."""
    import matplotlib.pyplot as plt

    schemes = list(dict.fromkeys(points.scheme))
    letters = [chr(65 + k) for k in range(len(schemes))]
    fig, panels = plt.subplot_mosaic(
        [letters, ["bars"] * len(schemes)], figsize=(2.9 * len(schemes) + 2.2, 7.4), constrained_layout=True
    )
    for k, scheme in enumerate(schemes):  # (a): one panel a scheme, so that no curve hides another
        ax = panels[letters[k]]
        if k:
            ax.sharey(panels[letters[0]])
        st = scheme_style(scheme, line=False)
        c = curves[(curves.scheme == scheme) & (curves.run == "settled")]
        for _seed, g in c.groupby("seed"):
            ax.plot(g.episode, g.total_ee, color=st["color"], lw=0.6, alpha=0.35)
            e = g[np.isfinite(g.greedy_ee)]
            ax.plot(e.episode, e.greedy_ee, color=st["color"], lw=1.2, marker=st["marker"], ms=3, label=st["label"])
            if len(e):  # where training stopped: its last greedy evaluation, the value the settled bar shows
                ax.plot(
                    e.episode.iloc[-1], e.greedy_ee.iloc[-1], ls="none", marker=st["marker"], color=st["color"], ms=7
                )
        fixed = f"the figures' fixed count ({fixed_episodes})" if k == len(schemes) - 1 else "_"  # last in the key
        ax.axvline(fixed_episodes - 1, color="0.4", ls=":", lw=1.0, label=fixed)
        ax.set(xlabel="training episode", title=f"({chr(97 + k)}) {short_label(scheme)}")
        if k == 0:
            ax.set_ylabel("total EE (bit/J/Hz)")
        ax.grid(alpha=0.3)
    ax = panels["bars"]
    width = 0.38
    ticks = []
    for k, scheme in enumerate(schemes):
        st = scheme_style(scheme, line=False)
        episodes = []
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
            episodes.append(str(int(g.training_episodes.max())))
        ticks.append(f"{short_label(scheme)}\n{' | '.join(episodes)} ep.")  # the episodes under the bars
    ax.set_xticks(range(len(schemes)), ticks)
    ax.set(
        ylabel="total EE, greedy evaluation (bit/J/Hz)",
        title=f"({chr(97 + len(schemes))}) after the fixed count (open) and after settling or the cap (filled); "
        "under each pair: the episodes each trained",
    )
    ax.grid(alpha=0.3, axis="y")
    from matplotlib.patches import Patch

    key = Patch(facecolor="none", edgecolor="0.3", hatch="//", label="hatched: training not settled at its end")
    line = plt.Line2D([], [], color="0.4", lw=0.6, alpha=0.6, label="thin: the training curve (exploring)")
    dots = plt.Line2D([], [], color="0.2", lw=1.2, marker="o", ms=3, label="markers: greedy evaluations (judged)")
    stop = plt.Line2D([], [], color="0.2", ls="none", marker="o", ms=7, label="large marker: where training stopped")
    legend_outside(fig, list(panels.values()), where="right", extra=[line, dots, stop, key])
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


def scale_figure(df, gap, cost, growth, within: float = 0.10):
    """Beyond the paper's 3 users and 2 IRSs, against the size [N, S] (grouped by S, a line per S):
    (a) each scheme's total EE (its mean over the layouts, a faint point per layout), (b) its
    ratio to the upper bound's at the same layout (dotted: 1 - ``within``, the claims' band), (c)
    the local search's gap to the exhaustive one at each slot where S^N allowed both (bar: the
    worst), (d) what an expert slot costs and (e) what a training costs against N·S (counts; a
    marker per S, dashed the fitted growth a · (N·S)^b of the local search's cells), (f) the
    fitted exponents. ``df``, ``gap``, ``cost``, ``growth`` as :mod:`aisle.experiments.scale`
    returns them."""
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator

    sizes = sorted(set(zip(df.n_users, df.n_irs, strict=True)), key=lambda p: (p[1], p[0]))
    where = {sz: k for k, sz in enumerate(sizes)}
    fig, ax = plt.subplot_mosaic([["a", "b", "c"], ["d", "e", "f"]], figsize=(17, 9.4), constrained_layout=True)
    for scheme in dict.fromkeys(df.scheme):
        st = scheme_style(scheme)
        g = df[df.scheme == scheme]
        xs = np.array([where[(n, s)] for n, s in zip(g.n_users, g.n_irs, strict=True)])
        for key, col in (("a", "total_ee"), ("b", "vs_upper_bound")):
            ax[key].plot(xs, g[col], ls="none", marker=st["marker"], color=st["color"], alpha=0.25, ms=4)
            mean = g.assign(k=xs, s=g.n_irs.values).groupby(["s", "k"])[col].mean()
            for j, s_irs in enumerate(dict.fromkeys(mean.index.get_level_values("s"))):  # a line per S
                m = mean.loc[s_irs]
                ax[key].plot(m.index, m.values, **{**st, "label": st["label"] if j == 0 else "_"})
    groups = list(dict.fromkeys(s for _, s in sizes))
    for key in ("a", "b"):
        a = ax[key]
        a.set_xticks(range(len(sizes)), [f"N={n}\nS={s}" for n, s in sizes], fontsize=8)
        for s_irs in groups[1:]:  # a rule between the S groups
            a.axvline(min(where[p] for p in sizes if p[1] == s_irs) - 0.5, color="0.7", lw=0.8)
        a.grid(alpha=0.3)
    layouts = df.users_seed.nunique()
    ax["a"].set(
        ylabel="total EE (bit/J/Hz)",
        title=f"(a) total EE (line: mean over {layouts} layout{'s' if layouts != 1 else ''})",
    )
    ax["b"].axhline(1.0, color="0.4", lw=0.8, ls="--")
    ax["b"].axhline(1.0 - within, color="0.4", lw=0.8, ls=":")
    ax["b"].set(ylabel="total EE / the upper bound's (same layout)", title="(b) against the upper bound")
    c = ax["c"]
    if len(gap):
        gsz = sorted(set(zip(gap.n_users, gap.n_irs, strict=True)), key=lambda p: (p[1], p[0]))
        for k, (n, s) in enumerate(gsz):
            g = gap[(gap.n_users == n) & (gap.n_irs == s)]
            li = g.users_seed.rank(method="dense").values - 1
            slots = g.slot.values
            x = k + (li - (li.max() / 2)) * 0.18 + (slots - slots.max() / 2) * 0.03
            c.plot(x, 100 * g.gap, ls="none", marker="o", color="tab:blue", alpha=0.5, ms=4)
            c.plot([k - 0.35, k + 0.35], [100 * g.gap.max()] * 2, color="k", lw=1.5)
            c.text(k, 100 * g.gap.max(), f"{100 * g.same.mean():.0f} %\nsame", ha="center", va="bottom", fontsize=7)
        c.set_xticks(range(len(gsz)), [f"N={n}\nS={s}\n({s**n})" for n, s in gsz], fontsize=8)
        c.set_xlim(-0.6, len(gsz) - 0.4)
        top = max(1.0, 1.3 * 100 * float(gap.gap.max()))
        c.set_ylim(-0.05 * top, top)
    c.grid(alpha=0.3, axis="y")
    c.set(
        ylabel="1 - EE(local) / EE(exhaustive) (%)",
        title="(c) the local search's gap per slot (bar: the worst; S^N in brackets;\n"
        "% same: the slots where it picks the exhaustive search's association)",
    )
    markers = {s: m for s, m in zip(groups, "os^Dv", strict=False)}
    means = cost.groupby(["n_users", "n_irs", "search"], sort=True).mean(numeric_only=True).reset_index()
    fits = {r.cost: r for r in growth[growth.search == "local"].itertuples() if np.isfinite(r.b)}
    panels = {
        "d": (
            ("evaluated_per_slot", "associations evaluated", "tab:blue"),
            ("solved_per_slot", "associations solved", "tab:orange"),
            ("p2_solves_per_slot", "P2 solves", "tab:green"),
            ("p3_solves_per_slot", "P3 solves", "tab:purple"),
        ),
        "e": (
            ("expert_slot_evaluations", "the expert set's slots", "tab:blue"),
            ("training_slot_evaluations", "with the training's steps", "tab:red"),
        ),
    }
    for key, series in panels.items():
        a = ax[key]
        for col, label, color in series:
            fit = fits.get(col)
            text = f"{label} (∝ (N·S)^{fit.b:.2f})" if fit is not None else label
            if not (means[col] > 0).any():  # nothing on a log axis (P3 in closed form: no solves)
                a.plot([], [], ls="none", marker="o", color=color, mfc="none", label=f"{label}: none (not drawn)")
                continue
            for j, (_, m) in enumerate(means[means[col] > 0].iterrows()):
                a.plot(
                    m.ns,
                    m[col],
                    ls="none",
                    marker=markers.get(m.n_irs, "o"),
                    color=color,
                    mfc=color if m.search == "local" else "none",
                    ms=10 if col == "evaluated_per_slot" else 6,  # larger: "solved" often equals it
                    label=text if j == 0 else "_",
                )
            if fit is not None:
                ns = np.geomspace(means.ns.min(), means.ns.max(), 50)
                a.plot(ns, fit.a * ns**fit.b, color=color, lw=0.9, ls="--")
        a.set_xscale("log")
        a.set_yscale("log")
        ticks = sorted(set(means.ns))
        a.set_xticks(ticks, [f"{v:g}" for v in ticks], fontsize=7)
        a.minorticks_off()
        a.yaxis.set_major_locator(LogLocator(base=10.0, subs=(1.0, 2.0, 5.0)))  # labels within one decade too
        a.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:,.0f}"))
        a.grid(alpha=0.3)
        for s_irs in groups:  # the markers' key, drawn as the markers themselves
            a.plot([], [], ls="none", marker=markers[s_irs], color="0.3", label=f"S={s_irs}")
        # under the panel, where no marker lies (inside, the key hid the exhaustive cells' markers)
        a.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3, frameon=False)
        a.set_xlabel("N·S")
    ax["d"].set(ylabel="count per expert slot", title="(d) an expert slot (filled: local search, hollow: exhaustive)")
    ax["e"].set(ylabel="slot evaluations per training", title="(e) a training (expert set, then its episodes)")
    f = ax["f"]
    f.axis("off")
    handles, labels = ax["a"].get_legend_handles_labels()  # the schemes' key, here: not over (a)'s data
    f.legend(handles, labels, loc="upper center", ncol=3, fontsize=8, title="the schemes of (a) and (b)", frameon=False)
    rows = [
        (r.cost.replace("_", " "), f"{r.sizes}", f"{r.a:.3g}", f"{r.b:.2f}")
        for r in growth.itertuples()
        if np.isfinite(r.b)
    ]
    if rows:
        tab = f.table(
            cellText=rows,
            colLabels=["cost (local search)", "sizes", "a", "b"],
            colWidths=[0.46, 0.14, 0.2, 0.2],
            loc="lower center",
        )
        tab.auto_set_font_size(False)
        tab.set_fontsize(8)
        tab.scale(1.0, 1.4)
    else:
        f.text(0.5, 0.3, "no fit: fewer than 3 sizes with the local search", ha="center", va="center", fontsize=9)
    # the panel's title above its table, not above the schemes' key (which belongs to (a) and (b))
    f.text(
        0.5,
        0.44,
        "(f) the fitted growth a · (N·S)^b",
        transform=f.transAxes,
        ha="center",
        va="bottom",
        fontsize=plt.rcParams["axes.titlesize"],
    )
    return fig
