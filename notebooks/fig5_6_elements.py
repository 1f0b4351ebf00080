# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     notebook_metadata_filter: -jupytext.text_representation.jupytext_version,-jupytext.text_representation.format_version
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Figs. 5 and 6: total EE and average effective throughput against the number of elements
#
# Each IRS has J_b = J_I elements per side (`figures.fig5_6_elements`); every scheme runs at every
# size, the trained ones trained at that size. One greedy evaluation episode per scheme and seed; the mean over seeds is drawn.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# uses the paper profile's results and writes nothing (it shows its figure).
params_path = "../params.yaml"
profile = "paper"
runs_dir = None              # default: ../results/<profile>/runs
out_dir = None               # where to write <name>.png/.pdf/.csv/.json; None: write nothing

# %%
from pathlib import Path

from aisle.experiments import figures as F
from aisle.experiments.points import load
from aisle import plots

raw = load(params_path)
runs = Path(runs_dir) if runs_dir else Path(params_path).parent / "results" / profile / "runs"
print(f"profile {profile}; runs from {runs}")

# %%
df = F.sweep_data(runs, "fig5_6_elements")
fig = plots.sweep_figure(df, F.X_LABEL["fig5_6_elements"], (("total_ee", "total EE (bit/J/Hz)"), ("avg_effective_throughput", "average effective throughput (bit/s/Hz)")))
metrics = {"total_ee": F.figure_metrics(df, "total_ee"),
           "avg_effective_throughput": F.figure_metrics(df, "avg_effective_throughput")}
F.write_outputs(out_dir, "fig5_6_elements", fig, df, metrics, {"plot": F.wide(df, "x", "total_ee"), "throughput_plot": F.wide(df, "x", "avg_effective_throughput")})
df.pivot_table(index="scheme", columns="x_label", values="total_ee", sort=False)
