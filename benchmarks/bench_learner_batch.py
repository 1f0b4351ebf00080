"""Would training several agents in lock step pay? (issue 13's remaining lever; run by hand.)

An IQ-Learn update of the project's 64-64 Q-network costs 0.3-0.4 ms, nearly all of it torch's
per-operation overhead on tensors of a few thousand numbers. K trainings stepped together could
share each operation: their K networks as stacked weights (K, out, in), one batched matmul
(``torch.baddbmm`` / ``torch.bmm``) per layer and one fused Adam call over the stacked tensors.

This script measures, for K = 1, 2, 4, 8, 16:

- ``separate_ms``: K updates one after the other with the project's own core
  (``QNetwork.forward_cached`` / ``backward`` and ``agents.Adam``, the IQ-Learn loss gradient as
  ``IQLearn.update`` writes it, online-critic form: value term over every row);
- ``stacked_ms``: the same K updates as one stacked update;
- ``per_network_us``: the stacked time divided by K;

and whether the stacked update gives each network **the same bits** as its own update (after 200
updates from the same weights on the same minibatches). It does for this network and batch, but
not in general: for small matrices ``bmm`` takes other kernels than ``mm``, and ELU's vectorised
and scalar code round differently, so the built version (``aisle.learning.networks.QStack``,
measured by ``bench_lockstep.py``) keeps each network's matmuls and transcendental functions its
own calls (docs/benchmarks.md, "Trainings in lock step").

Usage: python benchmarks/bench_learner_batch.py [--updates 2000] [--out benchmarks/learner_batch.json]
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import time
from pathlib import Path

import torch

from aisle.learning.agents import Adam
from aisle.learning.networks import QNetwork

HERE = Path(__file__).resolve().parent
OBS, ACTIONS, HIDDEN, BATCH = 4, 8, (64, 64), 32
ALPHA, GAMMA, CHI_C = 0.01, 0.99, 0.5


def dq_of(q_all: torch.Tensor, action: torch.Tensor, done: torch.Tensor, b: int, ne: int) -> torch.Tensor:
    """d loss / d Q for the rows [states; next states] (leading axes broadcast): IQLearn.update's
    closed-form gradient of the chi^2 IQ loss, value term over all b rows, no target network."""
    top = q_all.amax(dim=-1, keepdim=True)
    e = torch.exp((q_all - top) / ALPHA)
    p = e / e.sum(dim=-1, keepdim=True)
    v_all = (top + ALPHA * torch.log(e.sum(dim=-1, keepdim=True))).squeeze(-1)
    v_next = v_all[..., b : 2 * b]
    keep = (1.0 - done) * GAMMA
    a = action[..., None]
    reward = q_all[..., :b, :].gather(-1, a).squeeze(-1) - keep * v_next
    er = reward[..., :ne]
    d_r = torch.cat([(er / (2.0 * CHI_C) - 1.0) / ne, torch.zeros(*er.shape[:-1], b - ne)], dim=-1)
    d_v = torch.full(d_r.shape, 1.0 / b)
    dq_s = (d_v[..., None] * p[..., :b, :]).scatter_add_(-1, a, d_r[..., None])
    return torch.cat([dq_s, (-(d_r + d_v) * keep)[..., None] * p[..., b : 2 * b, :]], dim=-2)


class Stacked:
    """K copies of the network as stacked weights, updated together."""

    def __init__(self, nets: list[QNetwork], lr: float):
        layers = list(zip(*[n._linear for n in nets], strict=True))
        self.w = [torch.stack([m.weight.detach().clone() for m in ls]) for ls in layers]  # (K, out, in)
        self.b = [torch.stack([m.bias.detach().clone() for m in ls]) for ls in layers]  # (K, out)
        self.params = [t for pair in zip(self.w, self.b, strict=True) for t in pair]
        self.opt = Adam(self.params, lr)

    def forward_cached(self, x):
        inputs, last = [], len(self.w) - 1
        for k, (w, b) in enumerate(zip(self.w, self.b, strict=True)):
            inputs.append(x)
            x = torch.baddbmm(b[:, None, :], x, w.transpose(1, 2))
            if k < last:
                x = torch.nn.functional.elu(x)
        return x, inputs

    def backward(self, inputs, dq):
        grads, delta = [], dq
        for k in range(len(self.w) - 1, -1, -1):
            grads.append(delta.sum(1))
            grads.append(torch.bmm(delta.transpose(1, 2), inputs[k]))
            if k > 0:
                delta = torch.bmm(delta, self.w[k]) * (inputs[k] + 1.0).clamp_(max=1.0)
        return grads[::-1]  # w0, b0, w1, b1, ...: the params' order


def batches(k: int, n: int, gen: torch.Generator):
    for _ in range(n):
        x = torch.randn(k, 2 * BATCH, OBS, generator=gen)
        a = torch.randint(ACTIONS, (k, BATCH), generator=gen)
        d = (torch.rand(k, BATCH, generator=gen) < 0.01).float()
        yield x, a, d


def run_separate(nets, opts, data):
    for x, a, d in data:
        for i, (net, opt) in enumerate(zip(nets, opts, strict=True)):
            with torch.no_grad():
                q, inputs = net.forward_cached(x[i])
                grads = net.backward(inputs, dq_of(q, a[i], d[i], BATCH, BATCH // 2))
            for p, g in zip(opt.params, grads, strict=True):
                p.grad = g
            opt.step()


def run_stacked(st: Stacked, data):
    for x, a, d in data:
        with torch.no_grad():
            q, inputs = st.forward_cached(x)
            grads = st.backward(inputs, dq_of(q, a, d, BATCH, BATCH // 2))
        for p, g in zip(st.params, grads, strict=True):
            p.grad = g
        st.opt.step()


def make(k: int, seed: int = 0):
    gen = torch.Generator().manual_seed(seed)
    nets = [QNetwork(OBS, ACTIONS, HIDDEN, gen) for _ in range(k)]
    return nets, [Adam(n.parameters(), 1e-4) for n in nets], Stacked(nets, 1e-4)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--updates", type=int, default=2000)
    ap.add_argument("--out", default=str(HERE / "learner_batch.json"))
    args = ap.parse_args()
    torch.set_num_threads(1)  # as each training worker runs (aisle.learning.loop)
    rows = []
    for k in (1, 2, 4, 8, 16):
        nets, opts, st = make(k)
        data = list(batches(k, args.updates, torch.Generator().manual_seed(1)))
        run_separate(nets, opts, data[:50])  # warm-up
        run_stacked(st, data[:50])
        t0 = time.perf_counter()
        run_separate(nets, opts, data)
        sep = (time.perf_counter() - t0) / args.updates * 1e3
        t0 = time.perf_counter()
        run_stacked(st, data)
        stk = (time.perf_counter() - t0) / args.updates * 1e3
        # bits: 200 updates from the same weights on the same minibatches, each way
        nets, opts, st = make(k, seed=2)
        check = list(batches(k, 200, torch.Generator().manual_seed(3)))
        run_separate(nets, opts, check)
        run_stacked(st, check)
        diff = max(
            float((st.w[j][i] - nets[i]._linear[j].weight.detach()).abs().max())
            for i in range(k)
            for j in range(len(st.w))
        )
        rows.append(
            {
                "k": k,
                "separate_ms": round(sep, 3),
                "stacked_ms": round(stk, 3),
                "per_network_us": round(stk / k * 1e3, 1),
                "speed_up": round(sep / stk, 2),
                "max_abs_weight_diff_after_200": diff,
            }
        )
        print(rows[-1], flush=True)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE, capture_output=True, text=True).stdout
    meta = {
        "machine": platform.platform(),
        "python": platform.python_version(),
        "torch": torch.__version__,
        "commit": commit.strip(),
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "updates": args.updates,
        "network": f"{OBS}-{'-'.join(map(str, HIDDEN))}-{ACTIONS} ELU, batch {BATCH} (+{BATCH} next states)",
    }
    Path(args.out).write_text(json.dumps({"meta": meta, "rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
