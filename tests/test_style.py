"""The figures' one look (aisle/analysis/style.py) and the settling figure's points."""

from __future__ import annotations

import copy

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from aisle.analysis.style import SCHEME_STYLE, legend_outside, scheme_style, sweep_notes  # noqa: E402
from aisle.config import ParamError  # noqa: E402
from aisle.experiments.points import SETTLE_WINDOW, figure_points, keys, load, resolve  # noqa: E402

from .conftest import PARAMS  # noqa: E402


def test_notes_name_the_lines_that_coincide_and_the_schemes_above_the_upper_bound():
    means = pd.DataFrame(
        {
            "aisle": [1.000, 2.000, 3.000],
            "upper_bound": [1.005, 2.010, 2.990],  # within 1 % of AISLE everywhere
            "fsd": [0.90, 1.50, 2.00],
            "planned": [0.95, 2.50, 2.80],  # above the upper bound at the second x only
            "random": [1.000, 2.000, 3.100],  # within 1 % of AISLE at two x, not the third
        }
    )
    notes = sweep_notes(means, rtol=0.01)
    coincide = [n for n in notes if "agree within" in n]
    assert coincide == ["AISLE and upper bound agree within 1% at every point (one line hides the other)"]
    above = [n for n in notes if n.startswith("above the upper bound")]
    # AISLE 3.000 against 2.990 at the third x: above by 0.3 %, beyond the 0.1 % margin
    assert len(above) == 1 and all(s in above[0] for s in ("AISLE", "planned", "random")) and "FSD" not in above[0]
    assert sweep_notes(means[["fsd", "planned"]]) == []  # no reference, no pair within 1 %


def test_lines_agree_only_where_both_are_drawn_at_the_same_points():
    """Two lines hide each other only if drawn at the same x, at least two of them: a scheme drawn
    at one x (or at a subset of the other's) is not said to coincide."""
    nan = float("nan")
    partial = pd.DataFrame({"aisle": [1.0, 2.0, 3.0], "fsd": [1.0, nan, nan]})
    assert sweep_notes(partial) == []
    single = pd.DataFrame({"aisle": [1.0], "fsd": [1.0]})
    assert sweep_notes(single) == []
    both = pd.DataFrame({"aisle": [1.0, 2.0], "fsd": [1.0, 2.001]})
    assert sweep_notes(both) == ["AISLE and FSD agree within 1% at every point (one line hides the other)"]


def test_every_scheme_has_one_distinct_look():
    looks = {(s.color, s.marker) for s in SCHEME_STYLE.values()}
    assert len(looks) == len(SCHEME_STYLE)
    assert len({s.short for s in SCHEME_STYLE.values()}) == len(SCHEME_STYLE)
    # a reference drawn hollow and dashed beneath, so a scheme on it stays visible
    ub, ai = scheme_style("upper_bound"), scheme_style("aisle")
    assert ub["mfc"] == "none" and ub["ls"] == "--" and ub["zorder"] < ai["zorder"]


def test_the_shared_legend_lies_outside_every_panel():
    fig, axes = plt.subplots(1, 2, figsize=(8, 3), constrained_layout=True)
    for ax in axes:
        for s in ("aisle", "fsd"):
            ax.plot([0, 1, 2], [1, 2, 3], **scheme_style(s))
    legend_outside(fig, axes, where="right")
    fig.canvas.draw()
    (leg,) = fig.legends
    assert [t.get_text() for t in leg.get_texts()] == ["AISLE", "FSD"]  # each label once
    box = leg.get_window_extent()
    for ax in axes:
        assert not box.overlaps(ax.get_window_extent())
    plt.close(fig)


def test_the_settling_figure_is_the_default_point_and_its_capped_retraining():
    raw = load(PARAMS)
    pts = figure_points(raw, "quick", "settling")
    default = [p for p in pts if p.x is None]
    capped = [p for p in pts if p.x is not None]
    assert {p.scheme for p in default} == {p.scheme for p in capped} == set(raw["figures"]["settling"]["schemes"])
    fig5 = {
        p.scheme: p
        for p in figure_points(raw, "quick", "fig5_6_elements")
        if p.x == raw["scenario"]["rows"] and p.seed == 0
    }
    for p in default:  # the fixed count: the very runs every other figure draws at its default
        assert p.overrides == ()
        assert keys(resolve(raw, "quick", p), "c") == keys(resolve(raw, "quick", fig5[p.scheme]), "c")
    cap = raw["figures"]["settling"]["quick"]["max_episodes"][0]
    for p in capped:
        lcfg = resolve(raw, "quick", p).lcfg
        assert (lcfg.settle_window, lcfg.max_episodes) == (SETTLE_WINDOW, cap)
        assert keys(resolve(raw, "quick", p), "c")[0] != keys(resolve(raw, "quick", fig5[p.scheme]), "c")[0]


def test_a_settling_cap_at_or_below_the_fixed_count_is_refused():
    raw = copy.deepcopy(load(PARAMS))
    raw["figures"]["settling"]["quick"]["max_episodes"] = [raw["experiments"]["profiles"]["quick"]["learning.episodes"]]
    with pytest.raises(ParamError, match=r"figures\.settling\.quick\.max_episodes"):
        figure_points(raw, "quick", "settling")


def test_a_bar_chart_says_its_bars_agree_not_that_a_line_hides_another():
    """Fig. 9 (starts, a categorical sweep) is drawn as bars: two schemes within 1 % are two bars of
    one height there, while a numeric sweep's lines hide one another."""
    from aisle.analysis.plots import sweep_figure

    def notes(x):
        rows = [("aisle", v, 0, ee) for v, ee in zip(x, (1.0, 2.0), strict=True)] + [
            ("fsd", v, 0, ee) for v, ee in zip(x, (1.0, 2.001), strict=True)
        ]
        df = pd.DataFrame(rows, columns=["scheme", "x", "seed", "total_ee"]).assign(x_label=lambda d: d.x.map(str))
        fig = sweep_figure(df, "x")
        return [t.get_text() for t in fig.texts if "agree within" in t.get_text()]

    assert notes([[0, 0], [100, 100]]) == [
        "AISLE and FSD agree within 1% at every point (their bars are of one height)"
    ]
    assert notes([10, 20]) == ["AISLE and FSD agree within 1% at every point (one line hides the other)"]


def test_the_settling_figures_large_marker_is_the_value_of_its_settled_bar():
    """Oracle: the committed free-space settling.csv (each settled run's final greedy evaluation,
    the bar of panel (f)): each scheme panel's large marker, 'where training stopped', sits at that
    run's last episode and that total EE, not on the exploring training curve's last episode."""
    from pathlib import Path

    from aisle.analysis.plots import settling_figure

    root = Path(__file__).resolve().parents[1] / "figures" / "free-space"
    curves, points = pd.read_csv(root / "settling_curves.csv"), pd.read_csv(root / "settling.csv")
    fig = settling_figure(curves, points, fixed_episodes=100)
    settled = points[points.run == "settled"].set_index("scheme")
    panels = {ax.get_title().split(") ", 1)[-1]: ax for ax in fig.axes}  # "(c) TDQ" -> TDQ
    for scheme, row in settled.iterrows():
        ax = panels[{"tdq_ddpg": "TDQ-DDPG"}.get(scheme, scheme.upper())]
        (marker,) = [ln for ln in ax.get_lines() if ln.get_markersize() == 7 and ln.get_linestyle() == "None"]
        assert marker.get_xdata()[0] == row.training_episodes - 1, scheme
        assert marker.get_ydata()[0] == pytest.approx(row.total_ee, rel=1e-12), scheme
    plt.close(fig)
