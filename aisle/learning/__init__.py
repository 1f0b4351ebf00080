"""Learning layer: the association MDP, expert data, and the agents (IQ-Learn, DQN, double DQN).

- :mod:`aisle.learning.env`: :class:`UavEnv`, the MDP as a gymnasium environment;
- :mod:`aisle.learning.expert`: traversal episodes from random starts, one file per scenario;
- :mod:`aisle.learning.networks`, :mod:`~aisle.learning.replay`, :mod:`~aisle.learning.agents`:
  the shared torch core (Q-network, replay buffer, update rules);
- :mod:`aisle.learning.loop`: training with checkpoints and resume, offline training, greedy runs;
- :mod:`aisle.learning.config`: the validated ``learning:`` section of params.yaml.
"""

from .agents import DQN, IQLearn, iq_loss, soft_value, td_loss
from ..config.learning import DQNConfig, IQConfig, LearningConfig
from .env import UavEnv, move_set, normalise_position
from .expert import ExpertData, load_or_generate
from .loop import greedy_episode, train, train_offline
from .networks import QNetwork
from .replay import ReplayBuffer

__all__ = ["UavEnv", "move_set", "normalise_position", "ExpertData", "load_or_generate", "QNetwork",
           "ReplayBuffer", "IQLearn", "DQN", "iq_loss", "td_loss", "soft_value", "train", "train_offline",
           "greedy_episode", "LearningConfig", "IQConfig", "DQNConfig"]
