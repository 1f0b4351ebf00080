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
# # The paper's claims beside ours
#
# Each quantitative claim of the paper's §IV next to the number our figures give (read from their
# CSVs in `figures_dir`), with one sentence on each difference. Written as `claims.md` and
# `claims.csv`.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# uses the paper profile's results and writes nothing (it shows its figure).
params_path = "../params.yaml"
profile = "paper"
runs_dir = None              # default: ../results/<profile>/runs
out_dir = None               # where to write <name>.png/.pdf/.csv/.json; None: write nothing

# %%
from pathlib import Path

# %%
from aisle.experiments.claims import claims_table, claims_markdown

figures_dir = Path(out_dir) if out_dir else Path(params_path).parent / "figures" / ("" if profile == "paper" else profile)
table = claims_table(figures_dir)
if out_dir is not None:
    table.to_csv(Path(out_dir) / "claims.csv", index=False)
    (Path(out_dir) / "claims.md").write_text(claims_markdown(table, profile))
    (Path(out_dir) / "claims.json").write_text(table.set_index("claim")[["paper", "ours"]].to_json(indent=2) + "\n")
table
