"""The schemes compared (docs/model.md, schemes): how each picks associations, moves and powers.

A declaration only (what :mod:`aisle.schemes` runs): the params sections that name schemes are
checked against it without loading the solvers or torch.
"""

from __future__ import annotations

import dataclasses

__all__ = ["SchemeSpec", "SCHEMES"]


@dataclasses.dataclass(frozen=True)
class SchemeSpec:
    """How a scheme picks associations, moves and powers.

    Attributes
    ----------
    name : str
    policy : {"iq", "dqn", "double_dqn", "ddpg", "traversal", "random", "plan", "circle"}
    motion : {"p2", "moves", "hover", "continuous"}
    reward : {"ee", "sum_rate"}
    fix_order : bool
        FSD's fixed decoding order.
    """

    name: str
    policy: str
    motion: str
    reward: str = "ee"
    fix_order: bool = False

    @property
    def trained(self) -> bool:
        return self.policy in ("iq", "dqn", "double_dqn", "ddpg")


SCHEMES: dict[str, SchemeSpec] = {
    s.name: s
    for s in (
        SchemeSpec("aisle", "iq", "p2"),
        SchemeSpec("upper_bound", "traversal", "p2"),
        SchemeSpec("fsd", "iq", "p2", fix_order=True),
        SchemeSpec("tdq", "dqn", "moves"),
        SchemeSpec("tdq_ddpg", "ddpg", "continuous"),
        SchemeSpec("tps", "double_dqn", "moves", reward="sum_rate"),
        SchemeSpec("random", "random", "p2"),
        SchemeSpec("hover", "traversal", "hover"),
        SchemeSpec("circle", "circle", "moves"),
        SchemeSpec("planned", "plan", "p2"),
    )
}
