"""Layer ``experiments``: the figure pipeline.

- :mod:`~aisle.experiments.points`: every run the figures need, from ``experiments:`` and
  ``figures:`` in params.yaml, identified by what decides its numbers (:mod:`aisle.identity`);
- :mod:`~aisle.experiments.executor`: independent runs in parallel (joblib: loky, or Dask);
- :mod:`~aisle.experiments.runner`: the ``expert`` and ``runs`` stages and the run store;
- :mod:`~aisle.experiments.figures` and :mod:`~aisle.experiments.claims`: the numbers behind each
  figure and the paper's claims beside ours;
- :mod:`~aisle.experiments.compare`: two run stores point by point;
- :mod:`~aisle.experiments.pipeline`: dvc.yaml and quick/dvc.yaml, written from one description.

Imports every layer below it (``schemes`` and ``analysis`` included); only ``cli`` imports it.
Submodules are imported where used (the figure notebooks need no torch, the runner does).
"""
