"""Every scheme end to end through `aisle run` on a tiny scenario: the result files, their numbers
recomputed from the model, the verifier, determinism, resume, imitation."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
import torch

import aisle.schemes as schemes
from aisle.cli import main
from aisle.config.learning import IQConfig
from aisle.learning.agents import IQLearn
from aisle.learning.expert import ExpertData, generate
from aisle.learning.log import LOG_COLUMNS, time_to_converge
from aisle.learning.loop import train_offline
from aisle.model.associations import all_associations
from aisle.model.channel import composite_gain
from aisle.model.energy import effective_throughput, flight_power
from aisle.model.noma import rates
from aisle.model.verify import verify
from aisle.results import read_slots_csv, slot_columns
from aisle.slot.traversal import traverse

from .conftest import PARAMS, TINY

ALL = list(schemes.SCHEMES)
TRAINED = [n for n, s in schemes.SCHEMES.items() if s.trained]


def run_cli(out, scheme, expert_dir, *extra, seed=0):
    args = [
        "run",
        "--scheme",
        scheme,
        "--params",
        str(PARAMS),
        "--out",
        str(out),
        "--seed",
        str(seed),
        "--quiet",
        "--set",
        f"learning.expert_dir={expert_dir}",
    ]
    for k, v in TINY.items():
        args += ["--set", f"{k}={v}"]
    for item in extra:
        args += ["--set", item]
    return main(args)


@pytest.fixture(scope="module")
def runs(tmp_path_factory, expert_dir):
    root = tmp_path_factory.mktemp("runs")
    for name in ALL:
        assert run_cli(root / name, name, expert_dir) == 0
    return root


def log_rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.mark.parametrize("name", ALL)
def test_files_follow_the_schema(runs, name, tiny):
    _, sc, lc = tiny
    out = runs / name
    header = (out / "slots.csv").read_text().splitlines()[0].split(",")
    assert header == slot_columns(3)
    assert header[:7] == ["t", "x", "y", "z", "vx", "vy", "vz"] and header[-3:] == ["p_flight_w", "p_comm_w", "ee"]
    summary = json.loads((out / "summary.json").read_text())
    for key in (
        "scheme",
        "seed",
        "total_ee",
        "avg_effective_throughput",
        "converge_episode",
        "solver_failures",
        "constraint_violations",
        "params",
    ):
        assert key in summary
    assert summary["scheme"] == name and summary["seed"] == 0
    # wall times are not results: they are beside the summary, not in it
    timing = json.loads((out / "summary.timing.json").read_text())
    assert not any(k.endswith("wall_s") for k in json.dumps(summary).split('"'))
    assert timing["eval_wall_s"] > 0 and (timing["train_wall_s"] > 0) == schemes.SCHEMES[name].trained
    assert summary["params"]["scenario"]["slots"] == TINY["scenario.slots"]
    log = log_rows(out / "training.csv")
    assert list(log[0].keys()) == list(LOG_COLUMNS) if log else True
    assert (out / "training.csv").read_text().splitlines()[0] == ",".join(LOG_COLUMNS)
    assert len(log) == (lc.episodes if schemes.SCHEMES[name].trained else 0)


@pytest.mark.parametrize("name", ALL)
def test_slots_recompute_from_the_model_and_pass_the_verifier(runs, name, tiny):
    """Gains from positions and associations (eq. 12), rates from gains, powers and order
    (eq. 13), flight power from the velocity (eq. 15), EE: all to 1e-9."""
    _, sc, _ = tiny
    tab = read_slots_csv(runs / name / "slots.csv")
    T = sc.slots
    assert len(tab["t"]) == T and np.array_equal(tab["t"], np.arange(T))
    positions = np.vstack([sc.start_xyz, tab["position"]])
    np.testing.assert_allclose(tab["velocity"], np.diff(positions, axis=0) / sc.slot_s, rtol=1e-12, atol=1e-12)
    gains = np.array([composite_gain(sc, tab["position"][t], tab["assoc"][t]) for t in range(T)])
    np.testing.assert_allclose(tab["gains_w"], gains, rtol=1e-9)
    r = rates(tab["gains_w"], tab["powers_w"], tab["order"], sc.noise_w)
    np.testing.assert_allclose(tab["rates_bps_hz"], r, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(tab["p_flight_w"], flight_power(sc, tab["velocity"][:, :2]), rtol=1e-9)
    np.testing.assert_allclose(tab["p_comm_w"], sc.eta * tab["powers_w"].sum(axis=1), rtol=1e-9)
    ee = r.sum(axis=1) / (tab["p_flight_w"] + tab["p_comm_w"])
    np.testing.assert_allclose(tab["ee"], ee, rtol=1e-9)
    report = verify(sc, positions, tab["assoc"], tab["order"], tab["powers_w"])
    assert report.ok, str(report)
    summary = json.loads((runs / name / "summary.json").read_text())
    assert summary["total_ee"] == pytest.approx(tab["ee"].sum(), rel=1e-12)
    assert summary["avg_effective_throughput"] == pytest.approx(
        effective_throughput(tab["rates_bps_hz"], sc.r_min_bps_hz), rel=1e-12
    )
    assert summary["constraint_violations"] == 0


@pytest.mark.parametrize("warm", [True, False])
def test_upper_bound_is_the_traversal_from_l0(runs, tiny, warm, expert_dir, tmp_path):
    """Independent oracle: run_slot for every association, the best kept; warm, each association
    starts from its own solution of the slot before; not warm, the paper's traverse()."""
    from aisle.slot.run import run_slot

    _, sc, _ = tiny
    if warm:
        out = runs / "upper_bound"
    else:
        out = tmp_path / "cold"
        assert run_cli(out, "upper_bound", expert_dir, "learning.warm_start=false") == 0
    tab = read_slots_csv(out / "slots.csv")
    assocs = all_associations(sc)
    pos, pv, last = sc.start_xyz, None, None
    for t in range(sc.slots):
        if warm:
            recs = [
                run_slot(sc, pos, pv, a, start=None if last is None else (last[k].order, last[k].powers_w))
                for k, a in enumerate(assocs)
            ]
        else:
            recs = traverse(sc, pos, pv).records
        best = recs[int(np.argmax([r.ee for r in recs]))]
        np.testing.assert_array_equal(tab["position"][t], best.position)
        np.testing.assert_array_equal(tab["assoc"][t], best.assoc)
        np.testing.assert_array_equal(tab["powers_w"][t], best.powers_w)
        pos, pv, last = best.position, best.velocity_xy, recs


def test_hover_stays_and_fsd_keeps_its_order(runs, tiny):
    _, sc, _ = tiny
    hov = read_slots_csv(runs / "hover" / "slots.csv")
    np.testing.assert_array_equal(hov["position"], np.tile(sc.start_xyz, (sc.slots, 1)))
    fsd = read_slots_csv(runs / "fsd" / "slots.csv")
    want = np.argsort(composite_gain(sc, sc.start_xyz, fsd["assoc"][0]), kind="stable")
    np.testing.assert_array_equal(fsd["order"], np.tile(want, (sc.slots, 1)))


def test_trained_schemes_read_the_expert_set_of_their_scenario(runs, tiny):
    """The expert file a run names holds, as its first rows, the traversal episode the generator
    makes from scratch for that scenario."""
    from aisle.learning.expert import expert_episode

    _, sc, lc = tiny
    first = expert_episode(lc.train_scenario(sc), lc.expert_seed, 0, warm_start=lc.warm_start)
    for name in TRAINED:
        summary = json.loads((runs / name / "summary.json").read_text())
        stored = ExpertData.load(summary["expert"]["path"])
        np.testing.assert_array_equal(stored.pos[: sc.slots], first.pos)
        np.testing.assert_array_equal(stored.action[: sc.slots], first.action)


def _without_wall(path):
    rows = log_rows(path)
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in rows]


@pytest.mark.parametrize("name", TRAINED + ["random", "planned"])
def test_same_seed_same_files(runs, name, expert_dir, tmp_path):
    assert run_cli(tmp_path / "again", name, expert_dir) == 0
    assert (tmp_path / "again" / "slots.csv").read_bytes() == (runs / name / "slots.csv").read_bytes()
    assert (tmp_path / "again" / "summary.json").read_bytes() == (runs / name / "summary.json").read_bytes()
    assert _without_wall(tmp_path / "again" / "training.csv") == _without_wall(runs / name / "training.csv")


@pytest.mark.parametrize("name", ["aisle", "tdq", "random"])
def test_another_seed_other_numbers(runs, name, expert_dir, tmp_path):
    assert run_cli(tmp_path / "seed1", name, expert_dir, seed=1) == 0
    other = (tmp_path / "seed1" / "training.csv").read_bytes() + (tmp_path / "seed1" / "slots.csv").read_bytes()
    mine = (runs / name / "training.csv").read_bytes() + (runs / name / "slots.csv").read_bytes()
    assert other != mine


def test_serial_or_parallel_expert_generation_same_run(runs, tmp_path):
    """Two workers make the expert set in a fresh directory: the run equals the serial one."""
    assert run_cli(tmp_path / "par", "aisle", tmp_path / "expert2", "learning.workers=2") == 0
    assert (tmp_path / "par" / "slots.csv").read_bytes() == (runs / "aisle" / "slots.csv").read_bytes()
    assert _without_wall(tmp_path / "par" / "training.csv") == _without_wall(runs / "aisle" / "training.csv")


@pytest.mark.parametrize("name", ["aisle", "tps"])
def test_interrupted_and_resumed_equals_uninterrupted(name, expert_dir, tmp_path, monkeypatch):
    """Four episodes, a checkpoint every two; the run is stopped after the third episode (its line
    is in training.csv, its checkpoint is not), so the resume rewinds the log to two lines."""
    extra = ("learning.episodes=4", "learning.checkpoint_every=2")
    assert run_cli(tmp_path / "whole", name, expert_dir, *extra) == 0
    out = tmp_path / "resumed"
    real_train = schemes.train

    def interrupted(*args, **kwargs):
        def stop(episode, row):
            if episode == 2:
                raise KeyboardInterrupt

        return real_train(*args, **{**kwargs, "on_episode": stop})

    monkeypatch.setattr(schemes, "train", interrupted)
    assert run_cli(out, name, expert_dir, *extra) == 130
    assert (out / "checkpoint.pt").is_file() and not (out / "slots.csv").exists()
    assert len(log_rows(out / "training.csv")) == 3
    monkeypatch.setattr(schemes, "train", real_train)
    args = [
        "run",
        "--scheme",
        name,
        "--params",
        str(PARAMS),
        "--out",
        str(out),
        "--quiet",
        "--resume",
        "--set",
        f"learning.expert_dir={expert_dir}",
    ]
    for k, v in {**TINY, "learning.episodes": 4, "learning.checkpoint_every": 2}.items():
        args += ["--set", f"{k}={v}"]
    assert main(args) == 0
    assert (out / "slots.csv").read_bytes() == (tmp_path / "whole" / "slots.csv").read_bytes()
    assert _without_wall(out / "training.csv") == _without_wall(tmp_path / "whole" / "training.csv")
    assert len(log_rows(out / "training.csv")) == 4


@pytest.mark.slow
def test_iq_learn_agrees_with_the_expert_on_held_out_episodes(scenario):
    """Offline IQ-Learn on ten short expert episodes; two whole episodes (other starts) held out.
    Within an episode the expert mostly keeps one association, so held-out slots of the training
    episodes would test little: these states come from trajectories the agent never saw."""
    sc = scenario.replace(slots=25)
    data = ExpertData.concatenate(generate(sc, 11, range(12), workers=2, warm_start=True), {})
    held = np.isin(data.episode, [10, 11])
    train_set, test_set = data.select(~held), data.select(held)
    assert len(np.unique(train_set.action)) >= 3  # several associations to tell apart
    iq = IQConfig("value_expert", 0.01, 0.5, 1e-3, False, 4, 0, 1)
    agent = IQLearn(
        3,
        len(all_associations(sc)),
        train_set.transitions(sc),
        0.99,
        32,
        (64, 64),
        iq,
        online_capacity=1,
        learn_start=0,
        generator=torch.Generator().manual_seed(0),
    )
    train_offline(agent, 1500, np.random.default_rng(0))
    t = test_set.transitions(sc)
    assert np.mean(agent.q_values(t["obs"]).argmax(axis=1) == t["action"]) >= 0.9


def test_time_to_converge():
    log = lambda ee: [{"episode": k, "total_ee": v, "wall_s": 10.0 * (k + 1)} for k, v in enumerate(ee)]  # noqa: E731
    # mean of the last 5 is 2.0; from episode 3 on everything is within 1 %
    assert time_to_converge(log([1.0, 3.0, 1.5, 2.01, 1.99, 2.0, 2.0, 2.0])) == (3, 40.0)
    assert time_to_converge(log([2.0] * 4)) == (0, 10.0)
    assert time_to_converge(log([2.0, 2.0, 2.0, 2.0, 3.0])) == (None, None)  # the last lies outside
    assert time_to_converge([]) == (None, None)
