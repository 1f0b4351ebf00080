# Every figure is a stage: papermill executes its notebook with parameters from params.yaml.
# `dvc repro` rebuilds what changed; outputs are cached under .dvc/cache.
stages:
  scenario:
    cmd: >-
      mkdir -p results/notebooks && papermill notebooks/scenario.ipynb results/notebooks/scenario.ipynb -k python3 --cwd notebooks
      --no-progress-bar
      -p params_path ../params.yaml
      -p grid_n ${notebooks.scenario.grid_n}
      -p altitude_m ${notebooks.scenario.altitude_m}
      -p out_png ../figures/scenario.png
    deps:
      - notebooks/scenario.ipynb
      - aisle/config.py
      - aisle/channel.py
      - aisle/noma.py
      - aisle/energy.py
      - aisle/association.py
      - aisle/maps.py
      - aisle/plots.py
    params:
      - scenario
      - channel
      - energy
      - notebooks.scenario
    outs:
      - figures/scenario.png
      - results/notebooks/scenario.ipynb
  slot_solvers:
    cmd: >-
      mkdir -p results/notebooks && papermill notebooks/slot_solvers.ipynb results/notebooks/slot_solvers.ipynb
      -k python3 --cwd notebooks --no-progress-bar
      -p params_path ../params.yaml
      -p seed ${notebooks.slot_solvers.seed}
      -p n_p2_states ${notebooks.slot_solvers.n_p2_states}
      -p n_p3_states ${notebooks.slot_solvers.n_p3_states}
      -p out_png ../figures/slot_solvers.png
      -p out_csv ../figures/slot_solvers.csv
    deps:
      - notebooks/slot_solvers.ipynb
      - aisle/config.py
      - aisle/channel.py
      - aisle/noma.py
      - aisle/energy.py
      - aisle/association.py
      - aisle/solvers.py
      - aisle/power.py
      - aisle/trajectory.py
      - aisle/slot.py
      - aisle/studies.py
      - aisle/plots.py
    params:
      - scenario
      - channel
      - energy
      - noma
      - notebooks.slot_solvers
    outs:
      - figures/slot_solvers.png
      - figures/slot_solvers.csv
      - results/notebooks/slot_solvers.ipynb
  planning:
    cmd: >-
      mkdir -p results/notebooks && papermill notebooks/planning.ipynb results/notebooks/planning.ipynb
      -k python3 --cwd notebooks --no-progress-bar
      -p params_path ../params.yaml
      -p out_png ../figures/planning.png
      -p out_csv ../figures/planning.csv
    deps:
      - notebooks/planning.ipynb
      - aisle/__init__.py
      - aisle/association.py
      - aisle/channel.py
      - aisle/config.py
      - aisle/energy.py
      - aisle/learning/__init__.py
      - aisle/learning/agents.py
      - aisle/learning/config.py
      - aisle/learning/env.py
      - aisle/learning/expert.py
      - aisle/learning/loop.py
      - aisle/learning/networks.py
      - aisle/learning/replay.py
      - aisle/maps.py
      - aisle/noma.py
      - aisle/planning.py
      - aisle/plots.py
      - aisle/pool.py
      - aisle/power.py
      - aisle/results.py
      - aisle/schemes.py
      - aisle/slot.py
      - aisle/solvers.py
      - aisle/trajectory.py
      - aisle/verify.py
    params:
      - scenario
      - channel
      - energy
      - noma
      - metrics
      - learning
      - planning
    outs:
      - figures/planning.png
      - figures/planning.csv
      - results/notebooks/planning.ipynb
