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
# Each quantitative claim of the paper's §IV next to the number our figures give under each reading
# (read from their CSVs in `figures_dir/<reading>/`), with one sentence on each difference. Written as
# `<reading>/claims.md` and `.csv` per reading, and `claims.md` with a column per reading.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the claims of `profile`'s committed figures (figures/ or figures/quick/, a directory per
# reading) and writes nothing.
params_path = "../params.yaml"
profile = "paper"            # whose figures: "paper" or "quick"
out_dir = None               # where to write claims.md/.csv/.json (and <reading>/claims.*); None: write nothing

# %%
from pathlib import Path

from aisle.experiments import claims as C
from aisle.experiments.points import load, readings

figures_dir = Path(out_dir) if out_dir else Path(params_path).parent / "figures" / ("" if profile == "paper" else profile)
tables = {}
for reading in readings(load(params_path)):
    tables[reading] = C.claims_table(figures_dir / reading)
    C.write_claims(tables[reading], None if out_dir is None else figures_dir / reading, profile, reading)
table = C.readings_table(tables)
C.write_readings(table, out_dir, profile)
table
