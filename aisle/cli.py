"""Command-line interface.

``aisle params check [PATH]``
    Validate a params file.
``aisle run --scheme NAME [--params PATH] [--reading NAME] [--set key=value ...] [--seed N] --out DIR``
``[--expert-dir DIR] [--resume|--force] [--quiet]``
    Run one scheme (train it if it learns, then one evaluation episode; ``planned`` plans the whole
    trajectory) and write ``DIR/slots.csv``,
    ``DIR/training.csv`` and ``DIR/summary.json`` (schema: :mod:`aisle.results`; its wall times in
    ``DIR/summary.timing.json``).
``aisle expert [--params PATH] [--reading NAME] [--set key=value ...] [--expert-dir DIR] [--pairs N] [--quiet]``
    Make (or extend) the expert file of a scenario so that it holds N pairs (default: the largest
    of ``learning.expert_sizes``) and print its path.

``aisle mode check|env|exec -- CMD ...``
    The numeric mode (:mod:`aisle.numeric`): its readback (exit 1 outside the mode), its
    environment as ``export`` lines, or CMD run in it (e.g. a Dask worker on another machine).
``aisle experiments expert|runs|metrics|compare|remote|pipeline ...``
    The figure pipeline's stages (``runs --study calibration``: the calibration study's store),
    the figures' headline numbers as tables, two stores compared, whether the DVC remote holds run
    stores (``make pull`` asks first), the pipeline files written.

``--set`` values are read as YAML: numbers, strings, lists (``scenario.irs_xyz_m=[[250,250,30]]``).
Exit codes: 0 success; 2 bad input (one line on stderr naming it, no traceback, nothing written),
or a command that stores results started outside the numeric mode; 130 interrupted (a trained
scheme resumes with ``--resume``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .config import SCHEMES, ParamError, load_configs, load_params, parse_override, tuned_overrides

__all__ = ["main", "run_keys"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        self.exit(2, f"aisle: {message}\n")


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="aisle", description="AISLE workbench tools")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    params = sub.add_parser("params", help="parameter files")
    psub = params.add_subparsers(dest="action", required=True, parser_class=_Parser)
    check = psub.add_parser("check", help="validate a params file")
    check.add_argument("path", nargs="?", default="params.yaml", help="params file (default: params.yaml)")

    run = sub.add_parser("run", help="run one scheme and write its result files")
    run.add_argument("--scheme", required=True, help=f"one of {', '.join(SCHEMES)}")
    _common(run)
    run.add_argument("--seed", type=int, default=0, help="seed of every random choice of the run (default 0)")
    run.add_argument("--out", required=True, help="output directory")
    run.add_argument("--resume", action="store_true", help="continue training from DIR/checkpoint.pt")
    run.add_argument("--force", action="store_true", help="overwrite the result files of an earlier run in DIR")

    ex = sub.add_parser("experiments", help="the figure pipeline's stages (dvc.yaml runs these)")
    exsub = ex.add_subparsers(dest="action", required=True, parser_class=_Parser)
    for action, what in (
        ("expert", "make every expert file the profile's runs need"),
        ("runs", "compute every run of the profile's figures (a store keyed by inputs)"),
    ):
        a = exsub.add_parser(action, help=what)
        a.add_argument("--params", default="params.yaml", help="params file (default: params.yaml)")
        a.add_argument("--profile", default="paper", help="paper or quick (default: paper)")
        a.add_argument("--out", required=True, help="output directory")
        a.add_argument("--quiet", action="store_true", help="no progress bars")
        a.add_argument(
            "--study",
            default="figures",
            help="figures (every figure's points), calibration or tuning (the tuning search; default: figures)",
        )
        if action == "runs":
            a.add_argument("--expert", required=True, help="the expert stage's directory")
    cmp_ = exsub.add_parser("compare", help="compare two run stores point by point (exit 1 beyond --rtol)")
    cmp_.add_argument("a", help="a run store (results/<profile>/runs), or a figures directory")
    cmp_.add_argument("b", help="another run store, or figures directory")
    cmp_.add_argument("--rtol", type=float, default=1e-9, help="largest relative difference allowed (default 1e-9)")
    mt = exsub.add_parser("metrics", help="print every figure's headline numbers as small tables")
    mt.add_argument("--profile", default="paper", help="paper or quick (default: paper)")
    mt.add_argument("--figures", default=None, help="the figures directory (default: figures/ or figures/quick/)")
    mt.add_argument("--params", default="params.yaml", help="params file (default: params.yaml)")
    exsub.add_parser("remote", help="check that the default DVC remote holds run stores (exit 1 with why not)")
    pl = exsub.add_parser(
        "pipeline", help="write dvc.yaml, quick/dvc.yaml and figures/README.md from aisle/experiments/pipeline.py"
    )
    pl.add_argument("--check", action="store_true", help="exit 1 if the files differ from what would be written")

    mode = sub.add_parser("mode", help="the numeric mode every stored number is computed in")
    mode.add_argument(
        "action", choices=("check", "env", "exec"), help="check: read it back; env: export lines; exec: run CMD"
    )
    mode.add_argument("cmd", nargs=argparse.REMAINDER, help="exec: the command (after --)")

    expert = sub.add_parser("expert", help="make the expert file of a scenario")
    _common(expert)
    expert.add_argument(
        "--pairs", type=int, default=None, help="pairs the file must hold (default: the largest learning.expert_sizes)"
    )
    return parser


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--params", default="params.yaml", help="params file (default: params.yaml)")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a parameter (dotted key, YAML value); repeatable",
    )
    p.add_argument(
        "--expert-dir",
        default=None,
        metavar="DIR",
        help="where expert data are read and made (default: learning.expert_dir, results/expert under the "
        "working directory); files are keyed by scenario, so one directory serves every run",
    )
    p.add_argument(
        "--reading",
        default=None,
        metavar="NAME",
        help="apply a reading of experiments.readings (e.g. free-space) before the --set overrides",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bars")


def run_keys(configs, scheme: str, seed: int) -> tuple[str | None, str]:
    """(training key, evaluation key) of a run (:mod:`aisle.identity`): the training key is what a
    checkpoint must carry to be resumed."""
    from .identity import evaluation_key, runs_code, training_key

    spec, sc, lc = SCHEMES[scheme], configs.scenario, configs.learning
    code = runs_code()
    tk = training_key(scheme, seed, lc.train_scenario(sc), lc, code) if spec.trained else None
    return tk, evaluation_key(
        scheme,
        seed,
        sc,
        lc,
        code,
        tk,
        planning=configs.planning if spec.policy == "plan" else None,
        climb_mps=lc.dqn.climb_mps if spec.motion == "moves" else None,
    )


def _load(args, scheme: str | None = None):
    """Params with ``scheme``'s ``learning.tuned`` values, then the reading's and the ``--set``
    overrides -> Configs; ParamError on bad input."""
    raw = load_params(args.params)  # read once: the reading's and the scheme's values come from it too
    overrides = dict(parse_override(item) for item in args.overrides)
    if args.expert_dir is not None:
        overrides = {"learning.expert_dir": args.expert_dir, **overrides}
    if args.reading is not None:
        from .experiments.points import experiments_config, reading_overrides

        experiments_config(raw)
        overrides = {**reading_overrides(raw, args.reading), **overrides}
    if scheme is not None:
        overrides = {**tuned_overrides(raw, scheme), **overrides}
    return load_configs(raw, overrides)


def _fail(message: str) -> int:
    print(f"aisle: {message}", file=sys.stderr)
    return 2


def _load_computing_libraries() -> None:
    """Load what a run computes with (torch, numba, the solvers), so that the readback covers it."""
    import torch  # noqa: F401

    import aisle.slot.kernels  # noqa: F401  (numba)
    import aisle.solvers.compiled  # noqa: F401  (Clarabel's settings)


def _outside_mode(what: str) -> str | None:
    """The one-line refusal if this process is not in the numeric mode (checked once the libraries
    a run computes with are loaded), else None."""
    from .numeric import ModeError, require

    _load_computing_libraries()
    try:
        require(what)
    except ModeError as err:
        return str(err)
    return None


def _cmd_mode(args) -> int:
    import os
    import shlex

    from .numeric import ENV, NAME, describe, differences, enter

    if args.action == "env":
        print("\n".join(f"export {k}={shlex.quote(v)}" for k, v in ENV.items()))
        return 0
    if args.action == "exec":
        cmd = args.cmd[1:] if args.cmd[:1] == ["--"] else args.cmd
        if not cmd:
            return _fail("mode exec: no command given (aisle mode exec -- CMD ...)")
        enter()
        os.execvp(cmd[0], cmd)
    _load_computing_libraries()
    diffs = differences()
    print(f"numeric mode {NAME}: " + ("in the mode" if not diffs else "outside it: " + "; ".join(diffs)))
    print(describe())
    return 1 if diffs else 0


def _cmd_run(args) -> int:
    from .learning.loop import CheckpointError, load_checkpoint
    from .schemes import run_scheme

    if args.scheme not in SCHEMES:
        return _fail(f"--scheme: unknown scheme {args.scheme!r}; choose one of {', '.join(SCHEMES)}")
    if args.seed < 0:
        return _fail(f"--seed: must be >= 0 (got {args.seed})")
    try:
        configs = _load(args, args.scheme)
    except ParamError as err:
        return _fail(str(err))
    scenario = configs.scenario
    if args.scheme == "planned" and scenario.min_rate_bps_hz > 0:
        # its association step ranks by sum rate alone (docs/model.md): a floor would be ignored
        return _fail(f"noma.min_rate_bps_hz: the planned scheme takes no rate floor (got {scenario.min_rate_bps_hz:g})")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        return _fail(f"--out: {out} exists and is not a directory")
    earlier = [n for n in ("summary.json", "slots.csv", "training.csv", "checkpoint.pt") if (out / n).exists()]
    if earlier and not (args.force or args.resume):
        return _fail(
            f"--out: {out} holds an earlier run ({', '.join(earlier)}); pass --force to overwrite it "
            f"or --resume to continue its training"
        )
    refused = _outside_mode(f"a run in {out}")
    if refused:
        return _fail(refused)
    spec = SCHEMES[args.scheme]
    train_key, eval_key = run_keys(configs, args.scheme, args.seed)
    if args.resume:
        if not spec.trained:
            return _fail(f"--resume: scheme {args.scheme!r} does not train, there is nothing to resume")
        try:
            load_checkpoint(out / "checkpoint.pt", train_key)
        except CheckpointError as err:
            return _fail(f"--resume: {err}")
    # input is good: from here on, files are written
    out.mkdir(parents=True, exist_ok=True)
    for name in ("slots.csv", "summary.json", "summary.timing.json") + (
        () if args.resume else ("training.csv", "checkpoint.pt")
    ):
        (out / name).unlink(missing_ok=True)
    try:
        result = run_scheme(
            args.scheme,
            scenario,
            configs.learning,
            args.seed,
            out_dir=out,
            resume=args.resume,
            run_key=train_key,
            progress=not args.quiet,
            planning=configs.planning,
        )
    except KeyboardInterrupt:
        print("aisle: interrupted" + ("; continue with --resume" if spec.trained else ""), file=sys.stderr)
        return 130
    _write_run(out, args, configs, result, train_key, eval_key)
    if not args.quiet:
        print(f"{args.scheme}: total EE {result.episode.total_ee:.6g} bit/J/Hz over {scenario.slots} slots -> {out}")
    return 0


def _write_run(out: Path, args, configs, result, train_key, eval_key) -> None:
    from . import __version__
    from .files import write_record, write_text
    from .identity import recorded_params
    from .learning.log import LOG_COLUMNS
    from .results import run_summary, write_slots_csv

    if not result.log:
        write_text(out / "training.csv", ",".join(LOG_COLUMNS) + "\n")
    write_slots_csv(out / "slots.csv", configs.scenario, result.episode)
    write_record(
        out / "summary.json",
        run_summary(
            configs.scenario,
            result.scheme,
            result.seed,
            result.episode,
            result.eval_wall_s,
            result.trained,
            result.planning,
            train_key=train_key,
            eval_key=eval_key,
            params=recorded_params(
                configs.raw, SCHEMES[result.scheme].trained, SCHEMES[result.scheme].policy == "plan"
            ),
            overrides=list(args.overrides),
            aisle_version=__version__,
        ),
    )


def _cmd_expert(args) -> int:
    from .learning.expert import load_or_generate

    try:
        configs = _load(args)
    except ParamError as err:
        return _fail(str(err))
    scenario, lcfg = configs.scenario, configs.learning
    pairs = max(lcfg.expert_sizes) if args.pairs is None else args.pairs
    if pairs < 1:
        return _fail(f"--pairs: must be >= 1 (got {pairs})")
    refused = _outside_mode("expert data")
    if refused:
        return _fail(refused)
    train_sc = lcfg.train_scenario(scenario)
    data, path = load_or_generate(
        lcfg.expert_dir,
        train_sc,
        lcfg.expert_seed,
        pairs,
        lcfg.workers,
        progress=not args.quiet,
        warm_start=lcfg.warm_start,
    )
    print(f"{path}: {len(data)} pairs ({data.meta['episodes']} episodes of {train_sc.slots} slots)")
    return 0


def _cmd_compare(args) -> int:
    from .experiments.compare import compare_stores

    stores = [(Path(d) / "index.json").is_file() for d in (args.a, args.b)]
    figures = [(Path(d) / "fig7_power.csv").is_file() for d in (args.a, args.b)]
    if all(figures) and not all(stores):
        return _compare_figures(args)
    for store, ok in zip((args.a, args.b), stores, strict=True):
        if not ok:
            return _fail(f"{store}: neither a run store (no index.json) nor a figures directory")
    rows = compare_stores(args.a, args.b)
    worst = 0.0
    print("| figure | x | scheme | seed | total EE | slots | training |\n|---|---|---|---|---|---|---|")
    for r in rows:
        if "missing" in r:
            print(
                f"| {r['figure']} | {r['x']} | {r['scheme']} | {r['seed']} | "
                f"only in {'b' if r['missing'] == 'a' else 'a'} | | |"
            )
            worst = float("inf")
            continue
        tr = "-" if r["training"] is None else f"{r['training']:.1e}"
        where = f"| {r['figure']} | {r['x']} | {r['scheme']} | {r['seed']} |"
        print(f"{where} {r['total_ee']:.1e} | {r['slots']:.1e} | {tr} |")
        worst = max(worst, r["slots"], r["training"] or 0.0)
    print(f"largest relative difference {worst:.2e} (tolerance {args.rtol:g}) over {len(rows)} points")
    return 0 if worst <= args.rtol else 1


def _compare_figures(args) -> int:
    from .experiments.compare import compare_figures

    rows = compare_figures(args.a, args.b)
    print("| figure | scheme | point | seed | total EE a | total EE b | relative difference |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        where = f"| {r['figure']} | {r['scheme']} | {r['point']} | {r['seed']} |"
        print(f"{where} {r['a']:.6g} | {r['b']:.6g} | {r['rel']:.1e} |")
    worst = max((r["rel"] for r in rows), default=0.0)
    print(f"largest relative difference {worst:.2e} (tolerance {args.rtol:g}) over {len(rows)} points")
    return 0 if worst <= args.rtol else 1


def _cmd_experiments(args) -> int:
    if args.action == "compare":
        return _cmd_compare(args)
    if args.action == "remote":
        from .experiments.remote import remote_trouble

        trouble = remote_trouble()
        if trouble:
            print(f"aisle: {trouble}", file=sys.stderr)
            return 1
        return 0
    if args.action == "metrics":
        from .experiments.metrics import metrics_tables, render_metrics
        from .experiments.points import PROFILES, load, readings

        if args.profile not in PROFILES:
            return _fail(f"--profile: unknown profile {args.profile!r}; choose one of {list(PROFILES)}")
        try:
            names = list(readings(load(args.params)))
        except ParamError as err:
            return _fail(str(err))
        root = Path(args.figures or ("figures" if args.profile == "paper" else f"figures/{args.profile}"))
        if not root.is_dir():
            return _fail(f"--figures: no directory {root}")
        print(render_metrics(metrics_tables(root, names)), end="")
        return 0
    if args.action == "pipeline":
        from .experiments.pipeline import GENERATED, write
        from .sources import ROOT

        if args.check:
            stale = [
                rel
                for rel, text in GENERATED.items()
                if not (ROOT / rel).is_file() or (ROOT / rel).read_text() != text()
            ]
            if stale:
                print(f"aisle: out of date: {', '.join(stale)} (run `aisle experiments pipeline`)", file=sys.stderr)
                return 1
            return 0
        for path in write():
            print(path)
        return 0
    from .experiments.points import PROFILES, load

    if args.profile not in PROFILES:
        return _fail(f"--profile: unknown profile {args.profile!r}; choose one of {list(PROFILES)}")
    try:
        load(args.params)
    except ParamError as err:
        return _fail(str(err))
    from .experiments.runner import expert_stage, runs_stage

    refused = _outside_mode(f"the {args.action} stage's store")
    if refused:
        return _fail(refused)

    from .experiments.points import STUDIES

    if args.study not in STUDIES:
        return _fail(f"--study: unknown study {args.study!r}; choose one of {list(STUDIES)}")
    if args.action == "expert":
        for row in expert_stage(args.params, args.profile, args.out, progress=not args.quiet, study=args.study):
            print(f"{row['path']}: {row['pairs']} pairs ({row['episodes']} episodes) in {row['wall_s']:.1f} s")
        return 0
    try:
        done = runs_stage(args.params, args.profile, args.expert, args.out, progress=not args.quiet, study=args.study)
    except (FileNotFoundError, ParamError) as err:
        return _fail(str(err))
    print(", ".join(f"{k} {v:.1f}" if isinstance(v, float) else f"{k} {v}" for k, v in done.items()))
    return 0


def main(argv: list[str] | None = None) -> int:
    args = _build_parser().parse_args(argv)
    if args.command == "params" and args.action == "check":
        from .experiments.points import experiments_config

        try:
            configs = load_configs(args.path)
            experiments_config(configs.raw)
        except ParamError as err:
            print(f"{args.path}: {err}", file=sys.stderr)
            return 2
        print(f"{args.path}: ok: {configs.scenario.summary()}")
        return 0
    if args.command == "run":
        return _cmd_run(args)
    if args.command == "expert":
        return _cmd_expert(args)
    if args.command == "mode":
        return _cmd_mode(args)
    if args.command == "experiments":
        return _cmd_experiments(args)
    return 2  # pragma: no cover - argparse rejects other commands


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
