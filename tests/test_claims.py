"""The claims table read from the committed paper-profile figures."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from aisle.experiments.claims import claims_table

FIGURES = Path(__file__).resolve().parents[1] / "figures" / "as-printed"  # the paper profile, beta as printed
LAYOUTS = "across user layouts"  # the k-of-K rows (test_notebooks checks them against layouts_claims.csv)
CLAIMS = [
    "ordering (Figs. 5-8)",
    "0.8 %",
    "12,619 s",
    "FSD converges faster",
    "+49.9 %",
    "more elements",
    "1.4 to 0.9",
    "+55.6 %",
    "+7 bit/J/Hz",
    "0.08 to 1.55",
    "FSD close to AISLE",
    "TPS above TDQ",
    "upper bound bounds",
]


@pytest.fixture(scope="module")
def table():
    if not (FIGURES / "fig5_6_elements.csv").exists():
        pytest.skip("no paper-profile figures committed")
    return claims_table(FIGURES)


def test_every_claim_of_section_iv_has_its_row(table):
    single = table[~table.claim.str.contains(LAYOUTS, regex=False)]
    for key in CLAIMS:
        assert single.claim.str.contains(key, regex=False).sum() == 1, key
    assert table.ours.str.len().min() > 0 and table.note.str.len().min() > 40


def test_percentages_recompute_from_the_sweep_csvs(table):
    """Oracle: the sweep CSV read directly, points picked by their numeric x."""
    for name, claim, lo, hi in (("fig5_6_elements", "+49.9 %", 100, 250), ("fig7_power", "+55.6 %", 20, 30)):
        df = pd.read_csv(FIGURES / f"{name}.csv")
        a = df[df.scheme == "aisle"].astype({"x": float}).groupby("x").total_ee.mean()
        want = 100 * (a[hi] / a[lo] - 1)
        got = table.loc[
            table.claim.str.contains(claim, regex=False) & ~table.claim.str.contains(LAYOUTS), "ours"
        ].item()
        assert float(got.rstrip(" %")) == pytest.approx(want, abs=0.051)


def test_ordering_is_the_mean_over_figs_5_to_8(table):
    df = pd.concat(pd.read_csv(FIGURES / f"{n}.csv") for n in ("fig5_6_elements", "fig7_power", "fig8_slots"))
    m = df.groupby("scheme").total_ee.mean()
    want = " > ".join(
        {"aisle": "AISLE", "fsd": "FSD", "tdq": "TDQ", "tps": "TPS"}[s]
        for s in m[["aisle", "fsd", "tdq", "tps"]].sort_values(ascending=False).index
    )
    assert table.loc[table.claim.str.contains("ordering (Figs", regex=False), "ours"].item() == want


def test_a_figure_without_a_scheme_or_with_float_points_drops_only_its_claims(table, tmp_path):
    """Figures drawn without the upper bound, and a power sweep written as floats (20.0 dBm): the
    table is still made, the claims that need the upper bound are left out, the rest keep their
    numbers."""
    import shutil

    shutil.copytree(FIGURES, tmp_path / "f", ignore=shutil.ignore_patterns("*.png", "*.pdf", "quick"))
    d = tmp_path / "f"
    for name in ("fig5_6_elements", "fig7_power", "fig8_slots"):
        df = pd.read_csv(d / f"{name}.csv")
        df = df[df.scheme != "upper_bound"]
        if name == "fig7_power":
            df = df.assign(x=df.x.astype(float), x_label=df.x.astype(float).astype(str))
        df.to_csv(d / f"{name}.csv", index=False)
    other = claims_table(d)
    assert not other.claim.str.contains("more elements").any()
    for key in ("+55.6 %", "+49.9 %", "+7 bit/J/Hz"):
        got = other.loc[other.claim.str.contains(key, regex=False), "ours"].item()
        assert got == table.loc[table.claim.str.contains(key, regex=False), "ours"].item()


def test_fsd_against_aisle_from_each_start_recomputes_from_fig9(table):
    """Oracle: fig9_start.csv read directly; each start's percentage is FSD's total EE against
    AISLE's, (fsd - aisle) / aisle, as the row says, to the printed precision."""
    df = pd.read_csv(FIGURES / "fig9_start.csv")
    mean = df.groupby(["scheme", "x_label"]).total_ee.mean()
    got = table.loc[table.claim.str.contains("FSD close to AISLE", regex=False), "ours"].item()
    parts = dict(p.rsplit(": ", 1) for p in got.split(", ("))
    parts = {(k if k.startswith("(") else "(" + k): float(v.rstrip(" %")) for k, v in parts.items()}
    starts = sorted(df.x_label.unique())
    assert sorted(parts) == starts
    for start in starts:
        want = 100 * (mean["fsd", start] - mean["aisle", start]) / mean["aisle", start]
        assert parts[start] == pytest.approx(want, abs=0.51), start


def test_the_settled_ordering_is_read_from_the_settling_figure(table):
    """Oracle: settling.csv's settled runs read directly, and the episodes each took."""
    st = pd.read_csv(FIGURES / "settling.csv")
    done = st[st.run == "settled"].set_index("scheme")
    name = {"tdq_ddpg": "TDQ-DDPG"}  # the claims' short names: the others are the keys in capitals
    want = " > ".join(name.get(s, s.upper()) for s in done.total_ee.sort_values(ascending=False).index)
    row = table[table.claim.str.contains("trained until it settles", regex=False)]
    assert row.ours.item() == want
    for scheme, r in done.iterrows():
        tag = "" if r.settled else ", not settled"
        label = name.get(scheme, scheme.upper())
        assert f"{label} {r.total_ee:.2f} ({r.training_episodes} episodes{tag})" in row.note.item()


def _readme_claims_rows():
    """The README's table of claims: its header's readings and each row's cells."""
    lines = (FIGURES.parents[1] / "README.md").read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("| claim (paper) |"))
    rows = []
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip("|").split("|")])
    return rows[0], rows[2:]


def test_the_readme_claims_table_quotes_the_generated_numbers():
    """Each number of two or more digits in the README's table under a reading is, to the digits it
    shows, a number of the generated claims (figures/claims.md and the reading's notes) or of the
    reading's settling CSV (the episodes each training took): the README's table is written by
    hand, so it must not drift from what `make repro` wrote."""
    import re

    header, rows = _readme_claims_rows()
    root = FIGURES.parent
    assert len(rows) >= 10
    checked = 0
    for col, name in enumerate(header):
        reading = next((r for r in ("free-space", "as-printed") if name.startswith(r)), None)
        if reading is None:
            continue
        corpus = (root / "claims.md").read_text() + (root / reading / "claims.md").read_text()
        corpus += (root / reading / "settling.csv").read_text()
        # the README rounds ("9.4" for 9.44, "2.4x" for 2.42 ×): a number matches a generated one
        # that rounds to it at its digits; a range ("60-98") matches as written
        generated = re.findall(r"\d+(?:\.\d+)?", corpus)
        tokens = [t for r in rows for t in re.findall(r"\d+(?:\.\d+)?(?:-\d+)?", r[col].replace("²", ""))]
        for t in tokens:
            if len(t.replace(".", "")) < 2 or t in ("10", "1000"):  # one digit, "of 10", the cap
                continue
            if "-" in t:
                assert re.search(r"(?<![\d.])" + re.escape(t) + r"(?!\d)", corpus), (reading, t)
            else:
                digits = len(t.split(".")[1]) if "." in t else 0
                assert any(f"{float(g):.{digits}f}" == t for g in generated), (reading, t)
            checked += 1
    assert checked >= 25


def test_the_floors_row_counts_the_seeds_above_each_floor():
    """Oracle: a hand-written Fig. 5 table, the default point (the element count with the most
    seeds) read off it, and the seeds above circle and hover counted by hand."""
    import pandas as pd

    from aisle.experiments.claims import _floors

    rows = [(50, "circle", 0, 9.0), (50, "tdq", 0, 1.0)]  # another element count: not the default point
    rows += [(100, "circle", 0, 2.0), (100, "hover", 0, 0.5)]
    rows += [(100, "tdq", s, ee) for s, ee in enumerate((2.5, 1.0, 0.4))]
    rows += [(100, "aisle", s, ee) for s, ee in enumerate((3.0, 2.1, 2.2))]
    f5 = pd.DataFrame(rows, columns=["x", "scheme", "seed", "total_ee"])
    claim, figure, paper, ours, note = _floors(f5)
    assert ours == "AISLE 3/3 above circle, 3/3 above hover; TDQ 1/3 above circle, 2/3 above hover"
    assert "circle 2, hover 0.5" in note and "Below circle in some seed: TDQ (mean 1.3)" in note
    assert "AISLE (" not in note
    assert _floors(f5[f5.scheme != "hover"]) is None
    starts = {"greedy": {"start": 9.0}, "circle_user0": {"start": 1.5}, "circle_user1": {"start": 1.75}}
    note = _floors(f5, {"planned": {"starts": starts}})[4]
    assert "give 1.75 at best (user1; seed 0)" in note  # the best circle start, not the greedy one


def test_the_seed_ordering_row_reads_means_and_t_intervals():
    """Oracle: the mean and 95 % Student-t half-width by hand (t(0.975, 2) = 4.302653), the pairs
    judged on whether the intervals lie apart."""
    import numpy as np
    import pandas as pd

    from aisle.experiments.claims import _seed_ordering

    rows = [(100, "aisle", s, ee) for s, ee in enumerate((3.0, 3.1, 3.2))]
    rows += [(100, "fsd", s, ee) for s, ee in enumerate((2.0, 2.1, 2.2))]
    rows += [(100, "tdq", s, ee) for s, ee in enumerate((1.0, 2.0, 3.0))]
    rows += [(100, "tps", s, ee) for s, ee in enumerate((0.5, 0.6, 0.7))]
    rows += [(100, "upper_bound", 0, 4.0), (50, "aisle", 0, 9.0)]
    f5 = pd.DataFrame(rows, columns=["x", "scheme", "seed", "total_ee"])
    _, _, _, ours, note = _seed_ordering(f5)
    half = 4.302653 * 0.1 / np.sqrt(3)  # sd 0.1 over 3 seeds
    assert ours.startswith("upper bound 4 > AISLE 3.1 ± ")
    assert f"AISLE 3.1 ± {half:.2g} (n = 3)" in ours
    assert "AISLE > FSD: holds" in note  # 3.1 - 0.25 > 2.1 + 0.25
    assert "FSD ≈ TDQ: holds (means within 10 %)" in note  # 2.1 against 2.0
    assert "TDQ > TPS: not separated" in note  # TDQ's interval (sd 1) reaches below TPS's
    assert _seed_ordering(f5[f5.seed == 0]) is None


def test_the_end_of_a_path_is_measured_to_the_nearest_user_or_irs(scenario):
    """Oracle: distances by hand from a point beside IRS 0 and from the area's corner."""
    from aisle.experiments.figures import nearest_site_m

    sc = scenario.replace(
        users_xyz=np.array([[100.0, 0.0, 0.0], [400.0, 400.0, 0.0], [0.0, 400.0, 0.0]]),
        irs_xyz=np.array([[250.0, 250.0, 30.0], [250.0, 0.0, 30.0]]),
    )
    assert nearest_site_m(sc, [253.0, 254.0, 80.0]) == pytest.approx(5.0)  # IRS 0: 3-4-5, altitude aside
    assert nearest_site_m(sc, [0.0, 0.0, 100.0]) == pytest.approx(100.0)  # user 0
    assert nearest_site_m(sc, [500.0, 500.0, 50.0]) == pytest.approx(np.hypot(100.0, 100.0))  # user 1


def test_a_within_bound_is_rounded_up_never_below_the_value():
    """Oracle: hand-rounded values; "within x %" must not read below the share it bounds."""
    from aisle.experiments.claims import _pct_up

    assert _pct_up(0.00128) == "0.13"  # 0.128 %: "0.1" would understate it
    assert _pct_up(0.001) == "0.10"  # exact: not lifted
    assert _pct_up(0.0) == "0.00"
    assert _pct_up(float("nan")) == "nan"
    for share in np.linspace(0.0, 0.02, 57):
        assert float(_pct_up(share)) >= 100 * share - 1e-9


def test_the_planned_note_says_which_start_won():
    """Oracle: the planner keeps the start best after its first round; hand-made starts."""
    from aisle.experiments.claims import _planned_note

    greedy_won = {"greedy": {"first_round": 9.0}, "circle_user1": {"first_round": 8.5}}
    note = _planned_note({"starts": greedy_won, "end_to_nearest_site_m": 4.3}, 1.02)
    assert "refines it in place" in note and "4 m" in note and "user" not in note.split("nearest")[0]
    circle_won = {"greedy": {"first_round": 1.7}, "circle_user1": {"first_round": 3.8}}
    note = _planned_note({"starts": circle_won, "end_to_nearest_site_m": 4.1}, 2.4)
    assert "start over user 1" in note and "leaves the IRS" in note
    assert "does not beat" in _planned_note({"starts": circle_won, "end_to_nearest_site_m": 4.1}, 0.99)
    # the planner's own choice wins over the first-round maximum (it keeps the earlier start on a near tie)
    tie = {"starts": circle_won, "best_start": "greedy", "end_to_nearest_site_m": 4.1}
    assert "refines it in place" in _planned_note(tie, 1.5)
    assert _planned_note({"starts": circle_won}, 1.5).endswith("does better.")  # no end recorded


def test_fig4_convergence_panel_uses_the_seeds_every_size_has():
    """Oracle: the JSON's rule (the seeds every size has, here seed 0): the default size's extra
    seeds, one of which never settled, must not move its marker or make it a mean of the others."""
    import matplotlib

    matplotlib.use("Agg")
    from aisle.analysis.plots import fig4_figure

    rows = [("aisle", 2000, s, 8.0, c) for s, c in zip(range(3), (92.0, 96.0, np.nan), strict=True)]
    rows += [("aisle", 3000, 0, 8.5, 22.0)]
    points = pd.DataFrame(rows, columns=["scheme", "expert_pairs", "seed", "total_ee", "converge_episode"])
    points["training_episodes"] = 100
    curves = pd.DataFrame(
        {"scheme": "aisle", "expert_pairs": [2000, 2000, 3000], "seed": 0, "episode": [0, 1, 0], "total_ee": 8.0}
    )
    fig = fig4_figure(curves, points, line="upper_bound")
    panel = [ax for ax in fig.axes if ax.get_title().startswith("(c)")][0]
    ys = sorted(float(y) for line in panel.get_lines() for y in np.atleast_1d(line.get_ydata()) if np.isfinite(y))
    assert ys == [22.0, 92.0]  # seed 0 at both sizes (all seeds at 2000 would give 94.0)
