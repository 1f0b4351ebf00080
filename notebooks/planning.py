# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     notebook_metadata_filter: -jupytext.text_representation.jupytext_version,-jupytext.text_representation.format_version
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # The paper's upper bound is per-slot greedy: planning the whole trajectory
#
# The paper's "upper bound" runs the traversal from L0: in every slot, every association with P2
# (the slot's position, Dinkelbach + SCA) and P3 (order and powers), the best kept. Each slot sees only
# its own reachable ball of τV_max = 20 m. The scheme `planned` (`aisle/planning/`) optimises all T
# positions at once, alternating a convex restriction of the whole trajectory (the per-slot P2
# restriction coupled by C4, the sum of ratios by the quadratic transform) with the best association
# and P3 per slot, from the greedy run and from a fly-to-the-user-and-circle plan for each user.
#
# This notebook runs both on the scenario of `params.yaml` and shows where they fly.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook writes nothing
# (it shows its figure).
params_path = "../params.yaml"
overrides = {}
out_png = None            # where to write the figure (None: nowhere)
out_csv = None            # where to write its numbers (None: nowhere)

# %%
import aisle  # noqa: F401  (first: the numeric mode, aisle/numeric.py)

# isort: split
import numpy as np
import pandas as pd

from aisle.analysis.plots import trajectories_figure
from aisle.analysis.style import save_figure
from aisle.config import load_configs, load_params
from aisle.experiments import figures as F
from aisle.experiments.points import reading_of
from aisle.schemes import run_scheme

configs = load_configs(params_path, overrides)
scenario, lcfg, pcfg = configs.scenario, configs.learning, configs.planning
print(scenario.summary())

# %%
greedy = run_scheme("upper_bound", scenario, lcfg)
planned = run_scheme("planned", scenario, lcfg, planning=pcfg)
episodes = {"upper_bound": greedy.episode, "planned": planned.episode}   # keyed by scheme: one style per scheme
for name, ep in episodes.items():
    print(f"{name}: C1-C11: {ep.verify(scenario)}")
starts = pd.DataFrame([{"start": k, "total EE of the start": v[0], "after its first round": v[1]}
                       for k, v in planned.planning["starts"].items()])
print(f"planning: best start {planned.planning['best_start']}, {planned.planning['subproblem_solves']} subproblem solves, "
      f"{planned.planning['wall_s']:.1f} s")
starts

# %% [markdown]
# ## Totals

# %%
totals = pd.DataFrame([{"scheme": name, "total EE (bit/J/Hz)": ep.total_ee,
                        "avg effective throughput (bit/s/Hz)": ep.effective_throughput(scenario),
                        "last position (m)": np.round(ep.positions[-1], 1).tolist(),
                        "mean slot EE, last quarter": ep.ee[-max(1, ep.slots // 4):].mean()}
                       for name, ep in episodes.items()])
totals

# %%
table = F.episode_table(episodes)
totals = {name: ep.total_ee for name, ep in episodes.items()}
fig = trajectories_figure(scenario, table, totals, "Per-slot greedy (the paper's upper bound) and the planned trajectory")
save_figure(fig, out_png, "planning", table, out_csv, stamp=f"reading {reading_of(load_params(params_path, overrides))}")

# %% [markdown]
# ## What it means for the paper's upper bound
#
# On the default scenario (T = 200) the greedy run flies towards user 1, reaches IRS 1 at
# (250, 0, 30) m around slot 30 and stays there, serving user 1 from about 140 m away: near an IRS the
# reflected gain of a user alone on it grows as 1/d_UR², so within a 20 m ball staying is the best
# move, slot after slot. The planned trajectory flies on to user 1 and stays within a few metres of
# the point above it at the lowest altitude, and its total EE is more than twice the greedy one (the
# numbers are in the table above and in docs/benchmarks.md). The paper's "upper bound" is therefore
# the per-slot optimum of its decomposition, not a bound on what the system can reach, and the gaps
# the paper reports against it (AISLE about 0.8 % below it) measure how well a scheme imitates the
# per-slot greedy, not how far it is from the best trajectory.
