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
# # The paper's claims beside ours
#
# Each quantitative claim of the paper's §IV next to the number our figures give (read from their
# CSVs in `figures_dir`), with one sentence on each difference. Written as `claims.md` and
# `claims.csv`.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the claims of `profile`'s committed figures (figures/ or figures/quick/) and writes nothing.
params_path = "../params.yaml"
profile = "paper"            # whose figures: "paper" or "quick"
out_dir = None               # where to write claims.md/.csv/.json; None: write nothing

# %%
from pathlib import Path

from aisle.experiments import claims as C

figures_dir = Path(out_dir) if out_dir else Path(params_path).parent / "figures" / ("" if profile == "paper" else profile)
table = C.claims_table(figures_dir)
C.write_claims(table, out_dir, profile)
table
