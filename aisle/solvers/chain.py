"""Many copies of one compiled block solved as one Clarabel problem: a chain over T slots.

:class:`Chain` takes a :class:`~aisle.solvers.compiled.CompiledConic` block with two 3-vectors of
variables, ``prev`` and ``this``, and assembles T copies in which copy t's ``prev`` is copy t-1's
``this`` (copy 0's ``prev`` a fixed value, :meth:`Chain.set_start`). Its data come from the block's
recorded affine map (:meth:`~aisle.solvers.compiled.CompiledConic.data_map`) applied to every
copy's Parameters at once, into a sparsity pattern fixed per T: memory and time linear in T (cvxpy
building the whole problem needs memory quadratic in T, 4.8 GB at T = 200). The planner chains the
one-slot position restriction this way (:mod:`aisle.planning`).
"""

from __future__ import annotations

import time

import cvxpy as cp
import numpy as np
import scipy.sparse as sp

from .compiled import RETRY_STATUSES, CompiledConic, ParametricProblem, clarabel_settings, clarabel_status

__all__ = ["Chain"]


class Chain(ParametricProblem):
    """T copies of ``block`` chained through ``link = (prev, this)``.

    Parameters
    ----------
    block : CompiledConic
        Compiled once (its data map must be available); its objective must not involve ``prev``.
    t_slots : int
        T, the number of copies.
    link : (str, str)
        The block's variables joined between consecutive copies.

    :meth:`set` takes every block Parameter with a leading copy axis, ``(T, *shape)`` (a scalar sets
    every copy); :meth:`run` leaves ``values[this]`` of shape (T, 3) and :attr:`objective`.
    """

    def __init__(self, block: CompiledConic, t_slots: int, link: tuple = ("Lp", "L")):
        dm = block.data_map()
        super().__init__({name: (t_slots,) + shape for name, shape in block.shapes.items()})
        self.dm, self.T, self.link = dm, t_slots, link
        T = t_slots
        n_cols, m_rows = dm["mq"].shape[0], dm["mb"].shape[0]
        lp_c, lp_size, _ = dm["var_cols"][link[0]]
        l_c, l_size, _ = dm["var_cols"][link[1]]
        if lp_size != l_size:
            raise ValueError(f"link: {link[0]} and {link[1]} must have one size")
        lp = np.zeros(n_cols, bool)
        lp[lp_c : lp_c + lp_size] = True
        free = np.flatnonzero(~lp)
        nf = free.size
        local = np.full(n_cols, -1)
        local[free] = np.arange(nf)
        colmap = np.empty((T, n_cols), dtype=np.int64)  # block column -> global column (-1: the start)
        colmap[:, free] = np.arange(T)[:, None] * nf + local[free][None, :]
        colmap[0, lp] = -1
        colmap[1:, lp] = np.arange(T - 1)[:, None] * nf + local[l_c : l_c + l_size][None, :]
        self.colmap, self.lp_cols, self.n_global = colmap, np.flatnonzero(lp), T * nf
        self.this_global = colmap[:, l_c : l_c + l_size]  # (T, size)

        def entries(mat):
            """A block matrix's entries in the CSC order the recorded map uses: rows, columns."""
            coo = mat.tocoo()
            order = np.lexsort((coo.row, coo.col))
            return coo.row[order], coo.col[order]

        ar, ac = entries(dm["a_pattern"])
        rows = (np.arange(T)[:, None] * m_rows + ar[None, :]).ravel()
        cols = colmap[:, ac].ravel()
        kk, tt = np.tile(np.arange(ar.size), T), np.repeat(np.arange(T), ar.size)
        keep = cols >= 0
        self.a_prev = np.isin(ac, self.lp_cols)  # copy 0's entries on prev, moved to b
        order = np.lexsort((rows[keep], cols[keep]))
        self.a_k, self.a_t = kk[keep][order], tt[keep][order]
        self.a_indices = rows[keep][order].astype(np.int64)
        self.a_indptr = np.concatenate([[0], np.cumsum(np.bincount(cols[keep][order], minlength=self.n_global))])
        self.a_block_rc = (ar, ac)
        pr, pc = entries(dm["p_pattern"])
        if np.isin(pr, self.lp_cols).any() or np.isin(pc, self.lp_cols).any():
            raise ValueError(f"block: its objective depends on {link[0]}")
        prow, pcol = colmap[:, pr].ravel(), colmap[:, pc].ravel()
        pk, pt = np.tile(np.arange(pr.size), T), np.repeat(np.arange(T), pr.size)
        order = np.lexsort((prow, pcol))
        self.p_k, self.p_t = pk[order], pt[order]
        self.p_indices = prow[order].astype(np.int64)
        self.p_indptr = np.concatenate([[0], np.cumsum(np.bincount(pcol[order], minlength=self.n_global))])
        self.cones = list(dm["cones"]) * T
        self.theta = np.zeros((dm["n_theta"], T))
        self.theta[dm["const_col"]] = 1.0
        self.start = np.zeros(lp_size)
        self.objective = float("nan")
        self.retried = 0

    def set_start(self, value) -> None:
        """Copy 0's ``prev`` (the fixed start of the chain)."""
        self.start = np.asarray(value, float).reshape(self.start.shape)

    def set(self, **values) -> None:
        """Parameters of every copy: ``name=array of shape (T, *shape)``, or a scalar for all."""
        for name, value in values.items():
            v = np.asarray(value, float)
            if v.ndim == 0:
                v = np.full(self.shapes[name], float(v)) if name in self.shapes else v
            self._store(name, self._value(name, v))

    def _store(self, name, v):
        c, size = self.dm["cols"][name]
        axes = tuple(range(v.ndim - 1, 0, -1)) + (0,)  # Fortran order of each copy's value
        self.theta[c : c + size] = np.transpose(v, axes).reshape(size, self.T)

    def run(self, mode: str = "fast") -> str:
        """Assemble and solve (every mode: the chain has no cvxpy form of its own)."""
        import clarabel

        dm = self.dm
        a_vals = dm["ma"] @ self.theta  # (nnz of a block's A, T)
        b = dm["mb"] @ self.theta  # (rows, T)
        q_blk = dm["mq"] @ self.theta  # (cols, T)
        p_vals = dm["mp"] @ self.theta
        ar, ac = self.a_block_rc
        prev = np.flatnonzero(self.a_prev)  # copy 0: prev = start, to the right side
        b0 = b[:, 0].copy()
        np.subtract.at(b0, ar[prev], a_vals[prev, 0] * self.start[ac[prev] - self.lp_cols[0]])
        b[:, 0] = b0
        q = np.zeros(self.n_global)
        free_cols = self.colmap >= 0
        np.add.at(q, self.colmap[free_cols], q_blk.T[free_cols])
        a_mat = sp.csc_matrix(
            (a_vals[self.a_k, self.a_t], self.a_indices, self.a_indptr), shape=(b.size, self.n_global)
        )
        p_mat = sp.csc_matrix(
            (p_vals[self.p_k, self.p_t], self.p_indices, self.p_indptr), shape=(self.n_global, self.n_global)
        )
        t0 = time.perf_counter()
        sol = clarabel.DefaultSolver(p_mat, q, a_mat, b.T.ravel(), self.cones, dm["settings"]).solve()
        status = clarabel_status(sol) or cp.SOLVER_ERROR
        if status in RETRY_STATUSES:  # stalled: once more with equilibration (deterministic: fresh solver)
            settings = clarabel_settings(equilibrate_enable=True)
            sol = clarabel.DefaultSolver(p_mat, q, a_mat, b.T.ravel(), self.cones, settings).solve()
            status = clarabel_status(sol) or cp.SOLVER_ERROR
            self.retried += 1
        self.solve_time_s = time.perf_counter() - t0
        if status != cp.OPTIMAL:
            return status
        x = np.asarray(sol.x, float)
        self.values = {self.link[1]: x[self.this_global]}
        self.objective = -float(sol.obj_val)  # the blocks' objective has no constant: max f = -min(-f)
        return cp.OPTIMAL
