"""The package keeps its layers: no module imports from a layer above its own (or a sibling)."""

from __future__ import annotations

import ast
import shutil

from aisle.experiments.pipeline import notebook_modules
from aisle.sources import LAYERS, ROOT, all_modules, dependency_files, layer_of, layer_violations, module_file


def test_every_module_belongs_to_a_layer_and_imports_only_below():
    assert {layer_of(m) for m in all_modules()} == set(LAYERS)
    assert layer_violations() == []


def test_a_module_importing_upwards_is_caught(tmp_path):
    """Independent of the package as it is: plant an upward import in a copy and the check names it."""
    shutil.copytree(ROOT / "aisle", tmp_path / "aisle", ignore=shutil.ignore_patterns("__pycache__"))
    noma = tmp_path / "aisle" / "model" / "noma.py"
    noma.write_text(noma.read_text() + "\n\ndef _late():\n    from ..schemes import SCHEMES\n    return SCHEMES\n")
    slot_run = tmp_path / "aisle" / "slot" / "run.py"
    slot_run.write_text("from aisle.planning import planner\n" + slot_run.read_text())
    assert sorted(layer_violations(tmp_path)) == [
        ("aisle.model.noma", "aisle.schemes"),
        ("aisle.slot.run", "aisle.planning"),
        ("aisle.slot.run", "aisle.planning.planner"),
    ]


def test_each_layer_folder_says_what_it_holds_and_may_import():
    for layer, (prefixes, _) in LAYERS.items():
        for prefix in prefixes:
            path = module_file(prefix)
            if path.name != "__init__.py" or prefix == "aisle":
                continue
            doc = ast.get_docstring(ast.parse(path.read_text())) or ""
            assert doc.startswith(f"Layer ``{layer}``"), prefix
            assert "import" in doc.lower(), prefix


def test_the_scenario_notebook_needs_no_solver():
    files = dependency_files(notebook_modules("scenario"))
    assert not [f for f in files if f.startswith(("aisle/solvers/", "aisle/slot/", "aisle/learning/"))], files
