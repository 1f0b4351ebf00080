"""Layer ``analysis``: what the notebooks show beyond the runs: grid maps, solver studies against
their oracles, and every figure's drawing (one style per scheme). Imports the layers up to
``slot``; the figures' data come from ``experiments``, which imports this layer, not the reverse.
"""
