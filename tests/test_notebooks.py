"""Notebooks: committed clean with a parameters cell; executed by papermill with tiny parameters."""

from __future__ import annotations

import json

import pandas as pd

import papermill as pm
import pytest
import yaml

from .conftest import PARAMS, ROOT

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_source_notebook_is_clean(path):
    nb = json.loads(path.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert all(not c.get("outputs") and c.get("execution_count") is None for c in code)
    assert sum("parameters" in c.get("metadata", {}).get("tags", []) for c in nb["cells"]) == 1


def test_every_notebook_is_a_dvc_stage():
    stages = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
    deps = {d for st in stages.values() for d in st["deps"]}
    for nb in NOTEBOOKS:
        assert f"notebooks/{nb.name}" in deps
    for st in stages.values():
        for dep in st["deps"]:
            assert (ROOT / dep).exists(), dep


def test_scenario_notebook_writes_its_figure(tmp_path):
    out_png = tmp_path / "scenario.png"
    pm.execute_notebook(str(ROOT / "notebooks" / "scenario.ipynb"), str(tmp_path / "scenario.ipynb"),
                        parameters=dict(params_path=str(PARAMS), grid_n=5, altitude_m=80.0,
                                        out_png=str(out_png)),
                        kernel_name="python3", cwd=str(ROOT / "notebooks"), progress_bar=False)
    data = out_png.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > 10_000


def test_slot_solvers_notebook_writes_figure_and_numbers(tmp_path):
    out_png, out_csv = tmp_path / "slot_solvers.png", tmp_path / "slot_solvers.csv"
    pm.execute_notebook(str(ROOT / "notebooks" / "slot_solvers.ipynb"), str(tmp_path / "slot_solvers.ipynb"),
                        parameters=dict(params_path=str(PARAMS), n_p2_states=2, n_p3_states=3,
                                        out_png=str(out_png), out_csv=str(out_csv)),
                        kernel_name="python3", cwd=str(ROOT / "notebooks"), progress_bar=False)
    assert out_png.read_bytes().startswith(PNG_MAGIC)
    table = pd.read_csv(out_csv)
    assert sorted(table.study.unique()) == ["p2_vs_dense", "p3_sca_vs_exact"]
    assert (table.study == "p3_sca_vs_exact").sum() == 3
    assert table.gap.max() < 0.005          # both solvers at their oracles on these states


def test_planning_notebook_writes_figure_and_numbers(tmp_path):
    out_png, out_csv = tmp_path / "planning.png", tmp_path / "planning.csv"
    pm.execute_notebook(str(ROOT / "notebooks" / "planning.ipynb"), str(tmp_path / "planning.ipynb"),
                        parameters=dict(params_path=str(PARAMS), overrides={"scenario.slots": 8},
                                        out_png=str(out_png), out_csv=str(out_csv)),
                        kernel_name="python3", cwd=str(ROOT / "notebooks"), progress_bar=False)
    assert out_png.read_bytes().startswith(PNG_MAGIC)
    table = pd.read_csv(out_csv)
    assert sorted(table.scheme.unique()) == ["greedy (upper bound)", "planned"]
    assert (table.scheme == "planned").sum() == 8
    totals = table.groupby("scheme").ee.sum()
    assert totals["planned"] >= totals["greedy (upper bound)"] * (1 - 1e-12)
