"""Layer ``learning``: the association MDP, its expert data, and the agents that learn it.

- :mod:`~aisle.learning.env`: :class:`~aisle.learning.env.UavEnv`, the MDP as a gymnasium environment;
- :mod:`~aisle.learning.expert`: traversal episodes from random starts, one file per scenario;
- :mod:`~aisle.learning.networks`, :mod:`~aisle.learning.replay`, :mod:`~aisle.learning.agents`:
  the shared torch core (Q-network, replay buffer, the IQ-Learn, DQN and double DQN updates);
- :mod:`~aisle.learning.ddpg`: DDPG, the continuous half of TDQ's reference;
- :mod:`~aisle.learning.circle`: the ``circle`` floor, a fixed plan in the move set;
- :mod:`~aisle.learning.references`: the DQN and DDPG cores on tasks with published results;
- :mod:`~aisle.learning.loop`: training with checkpoints and resume, offline training, greedy runs;
- :mod:`~aisle.learning.log`: the training log and its convergence time (no torch);
- :mod:`~aisle.learning.cartpole`: IQ-Learn's published CartPole check, a task with a known expert.

Imports ``config``, ``identity`` (expert-file keys), ``model``, ``solvers`` and ``slot``; not
``planning``. Submodules are imported where used, so that reading a training log loads no torch.
"""
