"""Layer ``slot``: one time slot. P2, the UAV's position (:mod:`~aisle.slot.position`), P3, the SIC
order and powers (:mod:`~aisle.slot.power`), the two alternating (:mod:`~aisle.slot.run`), the
traversal over every association (:mod:`~aisle.slot.traversal`) and worker processes for it
(:mod:`~aisle.slot.pool`). Imports ``config``, ``model`` and ``solvers``.
"""
