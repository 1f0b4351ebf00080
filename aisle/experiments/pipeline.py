"""The DVC pipeline, written from one description: ``dvc.yaml`` (the paper profile, and the
scenario, solver and planning notebooks), ``quick/dvc.yaml`` (the figure pipeline at the quick
profile's sizes, into ``figures/quick/``) and ``tuning/dvc.yaml`` (the tuning search, ``make
tune``, never part of ``dvc repro``). ``aisle experiments pipeline`` rewrites them;
``tests/test_experiments.py`` checks that the committed files are what it writes.

Every stage's code deps cover the files its commands import, transitively
(:func:`aisle.sources.dependency_files`, by layer folder: :func:`code_deps`), so a hand-kept list
cannot miss one. The stages:

``calibration_runs`` -> ``calibration`` (the calibration study: the upper bound over β x σ² x
Z_min, its own run store; :mod:`aisle.experiments.calibration`), and ``expert`` -> ``runs`` -> one
stage per figure notebook and reading (``<figure>.<reading>``, into
``figures/<reading>/``; ``experiments.readings`` in params.yaml) -> ``claims.<reading>`` -> ``claims``
(one table, a column per reading). A figure notebook reads only the run store, so changing a plot
reruns no training; the run store (every reading's runs) is a ``persist`` output keyed by every
input of each run (:mod:`aisle.experiments.runner`).

Every output a stage declares is byte for byte the same on a rerun (wall times live beside the
run store's files, out of its hash: :mod:`aisle.files`), so a reproduction leaves git clean. The
executed notebooks (``results/<profile>/notebooks/``) are kept as the run's log but are not
outputs: papermill writes each cell's start and end time into them.
"""

from __future__ import annotations

import ast
from pathlib import Path

import yaml

from ..sources import ROOT, dependency_files
from .points import experiments_config, load, reading_of, readings

__all__ = [
    "FIGURE_NOTEBOOKS",
    "GENERATED",
    "code_deps",
    "pipeline",
    "render",
    "figure_index",
    "write",
    "notebook_modules",
]

#: The figure notebooks (notebooks/<name>.py), in stage order; claims comes last.
FIGURE_NOTEBOOKS = (
    "fig4_dataset_size",
    "fig5_6_elements",
    "fig7_power",
    "fig8_slots",
    "fig9_start",
    "trajectories",
    "qos",
    "fading",
    "near_field",
    "layouts",
    "settling",
)
#: tables a figure notebook writes beside its own CSV
_TABLES = {
    "layouts": ("layouts_claims.csv",),
    "settling": ("settling_curves.csv",),
    "near_field": ("near_field_slots.csv",),
}
#: the scale figure's tables beside its own CSV (scale_<key>.csv)
SCALE_TABLES = ("gap", "cost", "growth", "claims")
#: the params section a figure stage depends on, where it is not ``figures.<name>``
_FIGURE_PARAMS = {"fading": "notebooks.fading", "near_field": "figures.trajectories"}
_MODEL_SECTIONS = ["scenario", "channel", "energy", "noma", "metrics", "traversal", "learning", "planning"]


def notebook_modules(name: str) -> list[str]:
    """The ``aisle`` modules notebooks/<name>.py imports (read from its source)."""
    tree = ast.parse((ROOT / "notebooks" / f"{name}.py").read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "aisle"}
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "aisle":
            out.add(node.module)
            for a in node.names:
                cand = f"{node.module}.{a.name}"
                if (ROOT / Path(*cand.split("."))).with_suffix(".py").is_file():
                    out.add(cand)
    # importing a.b.c runs a/__init__ and a/b/__init__ too (as aisle.sources.package_imports counts them)
    return sorted({".".join(m.split(".")[:k]) for m in out for k in range(1, m.count(".") + 2)})


def _notebook_cmd(name: str, profile: str, params: dict, suffix: str = "") -> str:
    args = " ".join(f"-p {k} {v}" for k, v in params.items())
    return f"python -m aisle.experiments.notebook {name} results/{profile}/notebooks/{name}{suffix}.ipynb {args}"


def code_deps(modules) -> list[str]:
    """The DVC deps covering the source files ``modules`` load (:func:`dependency_files`): a file
    of a layer's folder (``aisle/model/episode.py``) counts as the folder (``aisle/model``), a file
    at the package's top stays a file. A stage then reruns when any file of a layer it uses
    changes, a little more often than it must, and its entry in dvc.lock is a few lines instead of
    one per file: DVC reads and rewrites the whole lock file around every stage it runs, so the
    lock's length is paid per stage (docs/benchmarks.md)."""
    out = set()
    for f in dependency_files(modules):
        parts = f.split("/")
        out.add("/".join(parts[:2]) if len(parts) > 2 else f)
    return sorted(out)


def _notebook_deps(name: str) -> list[str]:
    return [f"notebooks/{name}.py"] + code_deps(
        ["aisle.experiments", "aisle.experiments.notebook", *notebook_modules(name)]
    )


def _figure_stages(profile: str) -> dict:
    root_dir = "figures" if profile == "paper" else f"figures/{profile}"
    res = f"results/{profile}"
    names = list(readings(load(ROOT / "params.yaml")))
    run_deps = code_deps(["aisle.experiments.runner", "aisle.cli"])
    stages = {
        "expert": {
            "cmd": f"aisle experiments expert --profile {profile} --out {res}/expert --quiet",
            "deps": run_deps,
            "params": _MODEL_SECTIONS + ["experiments", "figures"],
            "outs": [{f"{res}/expert": {"persist": True}}],
        },
        "runs": {
            "cmd": f"aisle experiments runs --profile {profile} --expert {res}/expert --out {res}/runs --quiet",
            "deps": [f"{res}/expert"] + run_deps,
            "params": _MODEL_SECTIONS + ["experiments", "figures"],
            "outs": [{f"{res}/runs": {"persist": True}}],
        },
    }
    for reading in names:
        fig_dir = f"{root_dir}/{reading}"
        for name in FIGURE_NOTEBOOKS:
            outs = [{f"{fig_dir}/{name}.{ext}": {"cache": False}} for ext in ("png", "pdf", "csv")]
            outs += [{f"{fig_dir}/{csv}": {"cache": False}} for csv in _TABLES.get(name, ())]
            stages[f"{name}.{reading}"] = {
                "cmd": _notebook_cmd(
                    name,
                    profile,
                    {
                        "params_path": "../params.yaml",
                        "profile": profile,
                        "reading": reading,
                        "runs_dir": f"../{res}/runs",
                        "out_dir": f"../{fig_dir}",
                    },
                    suffix=f".{reading}",
                ),
                "deps": _notebook_deps(name) + [f"{res}/runs"],
                "params": [_FIGURE_PARAMS.get(name, f"figures.{name}"), f"experiments.readings.{reading}"],
                "outs": outs,
                "metrics": [{f"{fig_dir}/{name}.json": {"cache": False}}],
            }
    # the calibration study: its own run store (no training, no expert data) and one figure
    stages["calibration_runs"] = {
        "cmd": f"aisle experiments runs --profile {profile} --study calibration --expert {res}/expert"
        f" --out {res}/calibration --quiet",
        "deps": run_deps,
        "params": _MODEL_SECTIONS + ["experiments", "figures.calibration"],
        "outs": [{f"{res}/calibration": {"persist": True}}],
    }
    stages["calibration"] = {
        "cmd": _notebook_cmd(
            "calibration",
            profile,
            {
                "params_path": "../params.yaml",
                "profile": profile,
                "runs_dir": f"../{res}/calibration",
                "out_dir": f"../{root_dir}",
            },
        ),
        "deps": _notebook_deps("calibration") + [f"{res}/calibration"],
        "params": ["figures.calibration", "experiments.readings"],
        "outs": [{f"{root_dir}/calibration.{ext}": {"cache": False}} for ext in ("png", "pdf", "csv")]
        + [{f"{root_dir}/calibration_trap.csv": {"cache": False}}],
        "metrics": [{f"{root_dir}/calibration.json": {"cache": False}}],
    }
    # the scale study (beyond the paper's sizes): its own expert data and run store, and a figure per reading
    scale_outs = []
    if experiments_config(load(ROOT / "params.yaml")).scale is not None:
        study = ["experiments", "figures.scale"]
        stages["scale_expert"] = {
            "cmd": f"aisle experiments expert --profile {profile} --study scale --out {res}/scale_expert --quiet",
            "deps": run_deps,
            "params": _MODEL_SECTIONS + study,
            "outs": [{f"{res}/scale_expert": {"persist": True}}],
        }
        stages["scale_runs"] = {
            "cmd": f"aisle experiments runs --profile {profile} --study scale --expert {res}/scale_expert"
            f" --out {res}/scale --quiet",
            "deps": [f"{res}/scale_expert"] + run_deps,
            "params": _MODEL_SECTIONS + study,
            "outs": [{f"{res}/scale": {"persist": True}}],
        }
        for reading in names:
            fig_dir = f"{root_dir}/{reading}"
            tables = [f"{fig_dir}/scale_{key}.csv" for key in SCALE_TABLES]
            scale_outs += [f"{fig_dir}/scale.csv", f"{fig_dir}/scale.json", f"{fig_dir}/scale_claims.csv"]
            stages[f"scale.{reading}"] = {
                "cmd": _notebook_cmd(
                    "scale",
                    profile,
                    {
                        "params_path": "../params.yaml",
                        "profile": profile,
                        "reading": reading,
                        "runs_dir": f"../{res}/scale",
                        "out_dir": f"../{fig_dir}",
                    },
                    suffix=f".{reading}",
                ),
                # its gap and cost tables come from the model itself: every model section, not only the store
                "deps": _notebook_deps("scale") + [f"{res}/scale"],
                "params": _MODEL_SECTIONS
                + ["experiments.profiles", f"experiments.readings.{reading}", "figures.scale"],
                "outs": [{f"{fig_dir}/scale.{ext}": {"cache": False}} for ext in ("png", "pdf", "csv")]
                + [{t: {"cache": False}} for t in tables],
                "metrics": [{f"{fig_dir}/scale.json": {"cache": False}}],
            }
    claim_inputs = [f"{root_dir}/{r}/{n}.{ext}" for r in names for n in FIGURE_NOTEBOOKS for ext in ("csv", "json")]
    claim_inputs += scale_outs
    stages["claims"] = {
        "cmd": _notebook_cmd(
            "claims", profile, {"params_path": "../params.yaml", "profile": profile, "out_dir": f"../{root_dir}"}
        ),
        "deps": _notebook_deps("claims") + claim_inputs,
        "params": ["experiments.readings"],
        "outs": [{f"{root_dir}/{r}/claims.{ext}": {"cache": False}} for r in names for ext in ("md", "csv", "json")]
        + [{f"{root_dir}/claims.{ext}": {"cache": False}} for ext in ("md", "csv", "json")],
    }
    return stages


def _exploration_stages() -> dict:
    """The scenario, solver and planning notebooks (paper profile only)."""
    return {
        "scenario": {
            "cmd": _notebook_cmd(
                "scenario",
                "paper",
                {
                    "params_path": "../params.yaml",
                    "grid_n": "${notebooks.scenario.grid_n}",
                    "altitude_m": "${notebooks.scenario.altitude_m}",
                    "out_png": "../figures/scenario.png",
                },
            ),
            "deps": _notebook_deps("scenario"),
            "params": ["scenario", "channel", "energy", "notebooks.scenario"],
            "outs": [{"figures/scenario.png": {"cache": False}}, {"figures/scenario.pdf": {"cache": False}}],
        },
        "slot_solvers": {
            "cmd": _notebook_cmd(
                "slot_solvers",
                "paper",
                {
                    "params_path": "../params.yaml",
                    "seed": "${notebooks.slot_solvers.seed}",
                    "n_p2_states": "${notebooks.slot_solvers.n_p2_states}",
                    "n_p3_states": "${notebooks.slot_solvers.n_p3_states}",
                    "out_png": "../figures/slot_solvers.png",
                    "out_csv": "../figures/slot_solvers.csv",
                },
            ),
            "deps": _notebook_deps("slot_solvers"),
            "params": ["scenario", "channel", "energy", "noma", "notebooks.slot_solvers"],
            "outs": [
                {"figures/slot_solvers.png": {"cache": False}},
                {"figures/slot_solvers.pdf": {"cache": False}},
                {"figures/slot_solvers.csv": {"cache": False}},
            ],
        },
        "planning": {
            "cmd": _notebook_cmd(
                "planning",
                "paper",
                {
                    "params_path": "../params.yaml",
                    "out_png": "../figures/planning.png",
                    "out_csv": "../figures/planning.csv",
                },
            ),
            "deps": _notebook_deps("planning"),
            "params": _MODEL_SECTIONS,
            "outs": [
                {"figures/planning.png": {"cache": False}},
                {"figures/planning.pdf": {"cache": False}},
                {"figures/planning.csv": {"cache": False}},
            ],
        },
    }


def pipeline(profile: str) -> dict:
    """The dvc.yaml content of a profile (paper: with the exploration notebooks)."""
    stages = {}
    if profile == "paper":
        stages.update(_exploration_stages())
    stages.update(_figure_stages(profile))
    # `dvc plots show`: every figure the stages draw, as the image itself (all its series, drawn as
    # the notebook draws them; no Vega, so the page needs no network); paths relative to the file
    rel = "" if profile == "paper" else "../"
    plots = [
        rel + next(iter(o)) for st in stages.values() for o in st.get("outs", []) if next(iter(o)).endswith(".png")
    ]
    doc = {"stages": stages, "plots": plots}
    if profile != "paper":
        for st in stages.values():
            st["wdir"] = ".."
        doc = {"vars": ["../params.yaml"], **doc}
    return doc


def tuning_pipeline() -> dict:
    """``tuning/dvc.yaml``: the tuning search at the paper profile's sizes (issue 25;
    :mod:`aisle.experiments.tuning`): its expert data (the tuning layouts'), its run store and its
    table, into ``figures/tuning.*``. Not part of ``dvc repro``: ``make tune`` runs it."""
    res = "results/paper"
    run_deps = code_deps(["aisle.experiments.runner", "aisle.cli"])
    # every learning key but `tuned`: the search never applies the winners it writes there, so
    # writing them must not make its own lock stale (run keys leave `tuned` out too)
    learning = [f"learning.{k}" for k in load(ROOT / "params.yaml")["learning"] if k != "tuned"]
    sections = [learning if s == "learning" else [s] for s in _MODEL_SECTIONS]
    model = [k for part in sections for k in part]
    study = ["experiments", "figures.tuning"]
    stages = {
        "tuning_expert": {
            "cmd": f"aisle experiments expert --profile paper --study tuning --out {res}/tuning_expert --quiet",
            "deps": run_deps,
            "params": model + study,
            "outs": [{f"{res}/tuning_expert": {"persist": True}}],
        },
        "tuning_runs": {
            "cmd": f"aisle experiments runs --profile paper --study tuning --expert {res}/tuning_expert"
            f" --out {res}/tuning --quiet",
            "deps": [f"{res}/tuning_expert"] + run_deps,
            "params": model + study,
            "outs": [{f"{res}/tuning": {"persist": True}}],
        },
        "tuning": {
            "cmd": _notebook_cmd(
                "tuning",
                "paper",
                {
                    "params_path": "../params.yaml",
                    "profile": "paper",
                    "runs_dir": f"../{res}/tuning",
                    "out_dir": "../figures",
                },
            ),
            "deps": _notebook_deps("tuning") + [f"{res}/tuning"],
            "params": ["figures.tuning"],
            "outs": [{f"figures/tuning{end}": {"cache": False}} for end in (".png", ".pdf", ".csv", "_runs.csv")],
            "metrics": [{"figures/tuning.json": {"cache": False}}],
        },
    }
    for st in stages.values():
        st["wdir"] = ".."
    return {"vars": ["../params.yaml"], "stages": stages, "plots": ["../figures/tuning.png"]}


def render(profile: str) -> str:
    """The file's text (a header comment, then the YAML); ``profile`` "tuning" gives the tuning
    search's pipeline (:func:`tuning_pipeline`)."""
    where = "dvc.yaml" if profile == "paper" else f"{profile}/dvc.yaml"
    what = "the tuning search's pipeline (`make tune`)" if profile == "tuning" else f"the {profile} profile's pipeline"
    head = (
        f"# {where}: {what}. Written by `aisle experiments pipeline`\n"
        f"# (aisle/experiments/pipeline.py): edit that, not this file.\n"
    )
    doc = tuning_pipeline() if profile == "tuning" else pipeline(profile)
    return head + yaml.safe_dump(doc, sort_keys=False, width=120)


#: One line under each figure in the index: what it shows, and why a scheme can beat the paper's
#: "upper bound" where one does (it is the per-slot greedy optimum, not a bound on a trajectory).
CAPTIONS = {
    "scenario": "The area (users, IRSs, the UAV's start), the best association's sum rate and the IRS paths' share "
    "of the gain at 100 m, and the flight power of both energy models.",
    "slot_solvers": "The per-slot solvers against their oracles: P2 against a dense search, the penalty SCA (P3) "
    "against the exact optimum over every order, what a rate floor costs, the gaps over random states.",
    "planning": "The paper's upper bound (per-slot greedy) beside the whole-trajectory plan: the greedy UAV stops "
    "beside an IRS, the plan flies on to the user; this is why `planned` (and at times random) beats the 'bound'.",
    "fig4_dataset_size": "Fig. 4: total EE per training episode at each expert dataset size (band: training seeds), "
    "the upper bound dashed, and the episodes each scheme took to settle (hollow: never).",
    "fig5_6_elements": "Figs. 5 and 6: total EE and effective throughput against the elements per IRS. Schemes above "
    "the upper bound: it optimises each slot alone, not the trajectory.",
    "fig7_power": "Fig. 7: total EE against the UAV's transmit power (error bars: training seeds at the default).",
    "fig8_slots": "Fig. 8: total EE against the number of slots T (agents trained at T = 200), and each over the "
    "upper bound's at that T (where the schemes near it come apart).",
    "fig9_start": "Fig. 9: total EE from each UAV start (agents trained from the default start).",
    "trajectories": "Every scheme's path, altitude, served user and slot EE at the default point.",
    "qos": "What a per-user rate floor costs AISLE and the upper bound (total EE, the weakest user, and the slots "
    "that meet the floor where any does not).",
    "fading": "Fig. 5's designs under Rician NLoS draws (gamma = 10 dB): the faded mean total EE, its ratio to the "
    "LoS design with the 5-95 % band of the draws, and outage.",
    "near_field": "The trajectories' episodes with every IRS element's own spherical-wave path: total EE as "
    "designed, with per-element focusing and with eq. (10)'s plane-wave phases, and each slot's ratio.",
    "layouts": "The default point over user layouts: each scheme's total EE and its ratio to `planned`; every "
    "ordering claim in claims.md is counted over these layouts.",
    "settling": "The trained schemes at the default point trained on until they settle (or the cap), beside the "
    "fixed count every other figure uses: the episodes each needed and what settling changes.",
    "tuning": "The tuning search (make tune, not part of dvc repro): each learned scheme's configurations, their "
    "mean total EE over the tuning layouts and seeds, and the winner by the rule fixed before the search.",
    "scale": "Beyond the paper's 3 users and 2 IRSs: each scheme's total EE and its ratio to the upper bound over "
    "N users x S IRSs (several layouts a size), the local search's gap to the exhaustive one, and the cost per "
    "expert slot and per training against N·S (counts, with the fitted growth).",
    "calibration": "The upper bound's claims over beta x sigma^2 x Z_min against the paper's numbers, the distance "
    "that picks the headline reading, and the trap (planned over greedy) over beta x elements.",
}


def _stage_reading(name: str, raw: dict) -> str:
    """The reading a stage's figure shows: its own (``<figure>.<reading>``), the tuning search's, the
    calibration's every β, or the one params.yaml itself holds (the exploration notebooks)."""
    if "." in name:
        return name.split(".", 1)[1]
    if name == "tuning":
        return raw["figures"]["tuning"]["reading"]
    if name == "calibration":
        return "every β of its grid"
    return f"{reading_of(raw)} (params.yaml's own)"


def figure_index() -> str:
    """``figures/README.md``: every figure of the paper profile with the notebook, the params
    sections, the reading and the tables behind it (the quick profile's sit at the same names
    under ``figures/quick/``)."""
    lines = [
        "# The figures",
        "",
        "Written by `aisle experiments pipeline` from the pipeline's description (aisle/experiments/pipeline.py).",
        "Every figure of the paper profile (`dvc repro`), with the notebook that draws it, the params.yaml",
        "sections it depends on (beside every model section, through the run store), its reading, and the",
        "tables that hold every number it plots. The quick profile's (`make quick`) have the same names",
        "under `quick/`. A PNG's and a PDF's Title metadata name the figure and its reading. A figure the",
        "paper profile has not made yet (a reading added since the last `make repro`) links nowhere until then.",
        "",
        "| figure | reading | what it shows | notebook | params | tables |",
        "|---|---|---|---|---|---|",
    ]
    raw = load(ROOT / "params.yaml")
    for name, st in {**pipeline("paper")["stages"], **tuning_pipeline()["stages"]}.items():
        outs = [next(iter(o)) for o in st.get("outs", [])]
        png = [o for o in outs if o.endswith(".png")]
        if not png:
            continue
        rel = lambda path: path.removeprefix("figures/")  # noqa: E731
        notebook = next(d for d in st["deps"] if d.startswith("notebooks/"))
        reading = _stage_reading(name, raw)
        params = ", ".join(f"`{p}`" for p in st.get("params", [])) or "the model sections"
        tables = ", ".join(f"[{rel(o).rsplit('/', 1)[-1]}]({rel(o)})" for o in outs if o.endswith(".csv"))
        image = rel(png[0])
        caption = CAPTIONS[name.split(".", 1)[0]]
        lines.append(
            f"| [{image}]({image}) | {reading} | {caption} | [{notebook}](../{notebook}) | {params} | {tables or '-'} |"
        )
    return "\n".join(lines) + "\n"


#: Every file ``aisle experiments pipeline`` writes (relative to the checkout) and its text.
GENERATED = {
    "dvc.yaml": lambda: render("paper"),
    "quick/dvc.yaml": lambda: render("quick"),
    "tuning/dvc.yaml": lambda: render("tuning"),
    "figures/README.md": figure_index,
}


def write() -> list[Path]:
    """Write every file of :data:`GENERATED`."""
    out = []
    for rel, text in GENERATED.items():
        path = ROOT / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text())
        out.append(path)
    return out
