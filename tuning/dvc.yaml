# tuning/dvc.yaml: the tuning search's pipeline (`make tune`). Written by `aisle experiments pipeline`
# (aisle/experiments/pipeline.py): edit that, not this file.
vars:
- ../params.yaml
stages:
  tuning_expert:
    cmd: aisle experiments expert --profile paper --study tuning --out results/paper/tuning_expert --quiet
    deps:
    - aisle/__init__.py
    - aisle/cli.py
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/planning
    - aisle/results.py
    - aisle/schemes.py
    - aisle/slot
    - aisle/solvers
    - aisle/sources.py
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - traversal
    - learning.expert_sizes
    - learning.expert_pairs
    - learning.expert_seed
    - learning.expert_dir
    - learning.workers
    - learning.episodes
    - learning.settle_window
    - learning.settle_every
    - learning.settle_tol
    - learning.max_episodes
    - learning.train_slots
    - learning.train_start_xyz_m
    - learning.time_feature
    - learning.warm_start
    - learning.gamma
    - learning.batch
    - learning.hidden
    - learning.heads
    - learning.reward_scale
    - learning.checkpoint_every
    - learning.iq
    - learning.dqn
    - learning.ddpg
    - planning
    - experiments
    - figures.tuning
    outs:
    - results/paper/tuning_expert:
        persist: true
    wdir: ..
  tuning_runs:
    cmd: aisle experiments runs --profile paper --study tuning --expert results/paper/tuning_expert --out results/paper/tuning
      --quiet
    deps:
    - results/paper/tuning_expert
    - aisle/__init__.py
    - aisle/cli.py
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/planning
    - aisle/results.py
    - aisle/schemes.py
    - aisle/slot
    - aisle/solvers
    - aisle/sources.py
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - traversal
    - learning.expert_sizes
    - learning.expert_pairs
    - learning.expert_seed
    - learning.expert_dir
    - learning.workers
    - learning.episodes
    - learning.settle_window
    - learning.settle_every
    - learning.settle_tol
    - learning.max_episodes
    - learning.train_slots
    - learning.train_start_xyz_m
    - learning.time_feature
    - learning.warm_start
    - learning.gamma
    - learning.batch
    - learning.hidden
    - learning.heads
    - learning.reward_scale
    - learning.checkpoint_every
    - learning.iq
    - learning.dqn
    - learning.ddpg
    - planning
    - experiments
    - figures.tuning
    outs:
    - results/paper/tuning:
        persist: true
    wdir: ..
  tuning:
    cmd: python -m aisle.experiments.notebook tuning results/paper/notebooks/tuning.ipynb -p params_path ../params.yaml -p
      profile paper -p runs_dir ../results/paper/tuning -p out_dir ../figures
    deps:
    - notebooks/tuning.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/tuning
    params:
    - figures.tuning
    outs:
    - figures/tuning.png:
        cache: false
    - figures/tuning.pdf:
        cache: false
    - figures/tuning.csv:
        cache: false
    - figures/tuning_runs.csv:
        cache: false
    metrics:
    - figures/tuning.json:
        cache: false
    wdir: ..
plots:
- ../figures/tuning.png
