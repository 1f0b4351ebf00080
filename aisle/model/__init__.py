"""Layer ``model``: the system model of the paper, one module per physical concept.

:mod:`~aisle.model.channel` (eqs. 1-12), :mod:`~aisle.model.noma` (eq. 13, C7-C9),
:mod:`~aisle.model.energy` (eq. 15, EE), :mod:`~aisle.model.associations` (the action set, C1-C3),
:mod:`~aisle.model.verify` (the C1-C11 verifier) and :mod:`~aisle.model.episode` (a whole run as
arrays). Pure NumPy functions of a :class:`~aisle.config.Scenario`; imports only ``config``.
"""
