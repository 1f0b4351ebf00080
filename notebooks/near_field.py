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
# # The IRSs in their own near field (beyond the paper; beside the trajectories)
#
# A 100 × 100 IRS of λ/2 elements at 2.4 GHz is 6.25 m wide and its Fraunhofer distance about
# 625 m: every link to an IRS in the 500 m area is in its near field, while the model (eqs. 3-12)
# and Theorem 1's phases (eq. 10) are plane-wave. Here each scheme's episode of the trajectories
# figure (the default point) keeps its positions, associations, SIC orders and powers, and its
# channel is taken element by element with spherical waves (`aisle/model/near_field.py`): with
# per-element focusing phases (the best any phases do) and with eq. (10)'s phases (linear in the
# element index, as the plane-wave design sets them). The IRS geometry is ours (the paper gives
# none): a facade array facing the users' centroid, its elements isotropic and two-sided as eq. (12)
# assumes; the table counts the served user-slots with the UAV or the user behind the facade, which a
# real wall would shadow (docs/model.md, near field).

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the results of `profile` and writes nothing. Without that profile's run store (a fresh clone
# has none) it draws the profile's committed tables (its figures' CSVs) and says so.
params_path = "../params.yaml"
profile = "paper"            # whose results: "paper" (make repro) or "quick" (make quick)
reading = "free-space"       # which constants (experiments.readings): "as-printed" or "free-space"
runs_dir = None              # default: ../results/<profile>/runs
out_dir = None               # where to write near_field.png/.pdf/.csv/.json; None: write nothing

# %%
from aisle.analysis import plots
from aisle.experiments import figures as F

runs = F.runs_path(params_path, profile, runs_dir)
print(F.describe(runs, reading))

# %%
totals, slots = F.near_field_data(runs, reading)
fig = plots.near_field_figure(totals, slots)
metrics = {
    r.scheme: {
        "model_total_ee": r.model_total_ee,
        "focus_total_ee": r.focus_total_ee,
        "plane_total_ee": r.plane_total_ee,
        "plane_over_model": r.plane_total_ee / r.model_total_ee,
        "focus_over_model": r.focus_total_ee / r.model_total_ee,
        "behind_facade_share": r.behind_facade_share,
    }
    for r in totals.itertuples()
}
F.write_outputs(out_dir, "near_field", fig, totals, metrics, {"slots": slots}, reading=reading,
                profile=F.store_profile(runs))
totals.assign(plane_over_model=totals.plane_total_ee / totals.model_total_ee,
              focus_over_model=totals.focus_total_ee / totals.model_total_ee)
