"""One look for every figure: each scheme's colour, marker, line and display name, the legend
outside the data, and the notes a figure owes its reader (lines hidden under others, schemes above
the per-slot "upper bound").

Every figure of :mod:`aisle.analysis.plots` draws a scheme through :func:`scheme_style` and puts
its legend through :func:`legend_outside`, so that AISLE is the same red circle in Fig. 4, in the
trajectories and in the planning study.
"""

from __future__ import annotations

import dataclasses
import textwrap
from pathlib import Path

import numpy as np

from ..numeric import require

__all__ = [
    "Style",
    "SCHEME_STYLE",
    "SCHEME_LABEL",
    "short_label",
    "scheme_style",
    "legend_outside",
    "sweep_notes",
    "save_figure",
]


@dataclasses.dataclass(frozen=True)
class Style:
    """How one scheme is drawn and named. ``short``: its name in tick labels, tables and notes;
    ``hollow``: open markers, a dashed line, drawn first (a reference another scheme may lie on:
    the line under it stays visible through its markers)."""

    color: str
    marker: str
    label: str
    short: str
    hollow: bool = False


#: One style per scheme, the same in every figure.
SCHEME_STYLE = {
    "aisle": Style("tab:red", "o", "AISLE", "AISLE"),
    "upper_bound": Style("k", "s", "upper bound (per-slot greedy)", "upper bound", hollow=True),
    "fsd": Style("tab:blue", "^", "FSD", "FSD"),
    "tdq": Style("tab:green", "v", "TDQ", "TDQ"),
    "tdq_ddpg": Style("tab:pink", "<", "TDQ-DDPG", "TDQ-DDPG"),
    "tps": Style("tab:cyan", "D", "TPS", "TPS"),
    "random": Style("tab:gray", "x", "random association", "random"),
    "hover": Style("tab:brown", "+", "hover", "hover", hollow=True),
    "circle": Style("tab:olive", "P", "circle (fixed plan in the move set)", "circle", hollow=True),
    "planned": Style("tab:orange", "*", "planned (whole trajectory)", "planned", hollow=True),
}
#: Display names.
SCHEME_LABEL = {k: s.label for k, s in SCHEME_STYLE.items()}


def short_label(scheme: str) -> str:
    """The short display name (tick labels, tables, notes)."""
    return SCHEME_STYLE[scheme].short if scheme in SCHEME_STYLE else scheme


def scheme_style(scheme: str, line: bool = True) -> dict:
    """Matplotlib keywords for ``scheme`` (an unknown name gets a neutral style and itself as its
    label): colour, marker and label, and for a line, its style, width, marker size and order."""
    st = SCHEME_STYLE.get(scheme, Style("0.5", ".", scheme, scheme))
    kw = dict(color=st.color, marker=st.marker, label=st.label)
    if line:
        kw.update(ls="--" if st.hollow else "-", lw=1.2, ms=8 if st.hollow else 5, zorder=2 if st.hollow else 3)
        if st.hollow:
            kw["mfc"] = "none"
    return kw


def legend_outside(fig, axes, ncol: int | None = None, where: str = "lower center", extra=()) -> None:
    """One legend for the whole figure, outside every axes (``where``: "lower center" below the
    panels, "right" beside them), with each label once; ``extra``: labelled artists drawn nowhere
    (a key to a hatch or a marker). Needs a constrained layout."""
    seen = {}
    for ax in np.ravel(axes):
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if not lab.startswith("_"):
                seen.setdefault(lab, h)
    for h in extra:
        seen.setdefault(h.get_label(), h)
    if not seen:
        return
    if ncol is None:
        ncol = 1 if where == "right" else min(len(seen), 4)
    fig.legend(list(seen.values()), list(seen), loc=f"outside {where}", ncol=ncol, fontsize=8, frameon=False)


def sweep_notes(
    means, rtol: float = 0.01, reference: str = "upper_bound", hidden: str = "one line hides the other"
) -> list[str]:
    """What a reader of a sweep figure cannot see in it: the pairs of schemes whose lines agree
    within ``rtol`` at every x (one hides the other; both drawn at the same x, at least two of
    them; ``hidden`` says what the reader sees of it: a bar chart hides nothing, its bars are of
    one height), and the schemes above ``reference`` (the paper's "upper bound" is the per-slot
    greedy optimum, not a bound on a trajectory).

    Parameters
    ----------
    means : DataFrame
        One row per x, one column per scheme (the plotted means).
    """
    notes = []
    cols = [c for c in means.columns if means[c].notna().any()]
    for i, a in enumerate(cols):
        for b in cols[i + 1 :]:
            both = means[[a, b]].dropna()
            same_x = len(both) == means[a].notna().sum() == means[b].notna().sum()
            if same_x and len(both) >= 2 and np.allclose(both[a], both[b], rtol=rtol, atol=0.0):
                la, lb = short_label(a), short_label(b)
                notes.append(f"{la} and {lb} agree within {rtol:.0%} at every point ({hidden})")
    if reference in cols:
        above = [short_label(c) for c in cols if c != reference and (means[c] > means[reference] * (1 + 1e-3)).any()]
        if above:
            notes.append(
                f"above the upper bound somewhere: {', '.join(above)} (it is the per-slot greedy optimum, "
                "not a bound on a trajectory: docs/model.md)"
            )
    return notes


def notes_below(fig, notes, fontsize: float = 7.5) -> None:
    """Write ``notes`` (one line each, wrapped where one is wider than the figure) under the panels
    of a constrained-layout figure, with room kept for them and for the reading's stamp on the last
    line (:func:`aisle.experiments.figures.write_outputs`)."""
    width = int(fig.get_figwidth() * 72.0 / (0.55 * fontsize))  # characters a line holds, about
    notes = [part for n in notes if n for part in textwrap.wrap(n, width, subsequent_indent="  ")]
    line = 1.35 * fontsize / 72.0 / fig.get_figheight()  # one text line, as a fraction of the height
    fig.get_layout_engine().set(rect=(0.0, line * (len(notes) + 1), 1.0, 1.0 - line * (len(notes) + 1)))
    for k, note in enumerate(reversed(notes)):
        fig.text(0.005, line * (k + 1.2), note, fontsize=fontsize, color="0.3", va="bottom", ha="left")


def stamp_figure(fig, stamp: str) -> None:
    """``stamp`` (whose runs, which reading) in the figure's bottom right corner, legible at half
    width."""
    fig.text(0.998, 0.002, stamp, ha="right", va="bottom", fontsize=9, color="0.1", weight="bold")


def save_figure(fig, out_png, title: str, table=None, out_csv=None, stamp: str | None = None) -> None:
    """A figure as every figure of the project is written: ``out_png`` and the PDF beside it, both
    with ``title`` (and ``stamp``, which :func:`stamp_figure` also writes on the figure) in their
    metadata and without a date or a software version (so a rerun writes the same bytes), and
    ``table`` (every number it plots) to ``out_csv``. Refused outside the numeric mode, before
    anything is written; nothing for paths that are None (an interactive run)."""
    if stamp:
        stamp_figure(fig, stamp)
        title = f"{title}, {stamp}"
    if out_png is None and out_csv is None:
        return
    require(f"the figure {title}")
    if out_csv is not None and table is not None:
        table.to_csv(out_csv, index=False)
    if out_png is not None:
        fig.savefig(out_png, dpi=110, metadata={"Software": None, "Title": title})
        pdf = Path(out_png).with_suffix(".pdf")
        fig.savefig(pdf, metadata={"Creator": None, "Producer": None, "CreationDate": None, "Title": title})
