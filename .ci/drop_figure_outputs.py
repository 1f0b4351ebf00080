"""Delete the quick profile's figure outputs (figures, tables, metrics, claims: the outputs its
dvc.yaml keeps out of DVC's cache, which git tracks), so that the next `dvc repro quick/dvc.yaml`
runs every figure stage and writes each of them anew. The stores, which DVC caches, stay."""

import pathlib

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
for stage in yaml.safe_load((ROOT / "quick" / "dvc.yaml").read_text())["stages"].values():
    for out in stage.get("outs", []) + stage.get("metrics", []):
        ((path, options),) = out.items() if isinstance(out, dict) else ((out, {}),)
        if options.get("cache") is False:
            (ROOT / path).unlink()
