"""Figures of the workbook. Plotting only: the numbers come from the model modules."""

from __future__ import annotations

import numpy as np

from .config import Scenario
from .energy import flight_power, min_power_speed
from .maps import AltitudeMap

__all__ = ["scenario_figure"]


def _draw_sites(ax, scenario: Scenario) -> None:
    ax.scatter(scenario.users_xyz[:, 0], scenario.users_xyz[:, 1], marker="o", c="tab:blue",
               edgecolors="k", label="users", zorder=3)
    ax.scatter(scenario.irs_xyz[:, 0], scenario.irs_xyz[:, 1], marker="X", s=90, c="tab:red",
               edgecolors="k", label="IRSs", zorder=3)
    ax.scatter([scenario.start_xyz[0]], [scenario.start_xyz[1]], marker="^", s=90, c="tab:green",
               edgecolors="k", label="UAV start", zorder=3)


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
    fig, axes = plt.subplots(2, 2, figsize=(11, 9), constrained_layout=True)
    ax = axes[0, 0]
    _draw_sites(ax, scenario)
    for i, u in enumerate(scenario.users_xyz):
        ax.annotate(f"user {i}", u[:2], textcoords="offset points", xytext=(5, 5))
    for s, r in enumerate(scenario.irs_xyz):
        ax.annotate(f"IRS {s} ({r[2]:g} m)", r[:2], textcoords="offset points", xytext=(6, 6))
    ax.set(xlim=(-10, scenario.area_m[0] + 10), ylim=(-10, scenario.area_m[1] + 10),
           xlabel="x (m)", ylabel="y (m)", title="Area", aspect="equal")
    ax.legend(loc="upper left", fontsize=8)

    extent = (0.0, scenario.area_m[0], 0.0, scenario.area_m[1])
    z = amap.positions[0, 0, 2]
    for ax, data, label, title in (
            (axes[0, 1], amap.sum_rate, "sum rate (bit/s/Hz)", f"Best-association sum rate, equal powers, z = {z:g} m"),
            (axes[1, 0], amap.irs_share, "IRS share of |Q|^2", f"IRS share of the gain (best association), z = {z:g} m")):
        im = ax.imshow(data, origin="lower", extent=extent, cmap="viridis", aspect="equal")
        fig.colorbar(im, ax=ax, label=label, shrink=0.85)
        _draw_sites(ax, scenario)
        ax.set(xlabel="x (m)", ylabel="y (m)", title=title)

    ax = axes[1, 1]
    v = np.column_stack([speeds_mps, np.zeros_like(speeds_mps)])
    for model, style in (("paper", "-"), ("exact", "--")):
        label = "eq. (15)" + (f", floor {scenario.v_min_mps:g} m/s" if model == "paper" else "")
        if model == "exact":
            label = "exact (Zeng et al. 2019)"
        ax.plot(speeds_mps, flight_power(scenario, v, model), style, label=label)
        v_star = min_power_speed(scenario, model)
        ax.plot([v_star], flight_power(scenario, np.array([v_star, 0.0]), model), "o", color="k", ms=4)
    ax.axvline(scenario.v_max_mps, color="gray", lw=0.8, ls=":", label="V_max")
    ax.set(xlabel="horizontal speed (m/s)", ylabel="flight power (W)", title="Flight power",
           ylim=(100, None))
    ax.legend(fontsize=8)
    return fig
