# dvc.yaml: the paper profile's pipeline. Written by `aisle experiments pipeline`
# (aisle/experiments/pipeline.py): edit that, not this file.
stages:
  scenario:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/scenario.py -o results/paper/notebooks/scenario.src.ipynb
      && papermill results/paper/notebooks/scenario.src.ipynb results/paper/notebooks/scenario.ipynb -k python3 --cwd notebooks
      --no-progress-bar -p params_path ../params.yaml -p grid_n ${notebooks.scenario.grid_n} -p altitude_m ${notebooks.scenario.altitude_m}
      -p out_png ../figures/scenario.png
    deps:
    - notebooks/scenario.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/noma.py
    params:
    - scenario
    - channel
    - energy
    - notebooks.scenario
    outs:
    - figures/scenario.png:
        cache: false
  slot_solvers:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/slot_solvers.py -o results/paper/notebooks/slot_solvers.src.ipynb
      && papermill results/paper/notebooks/slot_solvers.src.ipynb results/paper/notebooks/slot_solvers.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p seed ${notebooks.slot_solvers.seed} -p n_p2_states ${notebooks.slot_solvers.n_p2_states}
      -p n_p3_states ${notebooks.slot_solvers.n_p3_states} -p out_png ../figures/slot_solvers.png -p out_csv ../figures/slot_solvers.csv
    deps:
    - notebooks/slot_solvers.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/analysis/studies.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/noma.py
    - aisle/slot/__init__.py
    - aisle/slot/kernels.py
    - aisle/slot/position.py
    - aisle/slot/power.py
    - aisle/slot/run.py
    - aisle/slot/traversal.py
    - aisle/solvers/__init__.py
    - aisle/solvers/compiled.py
    params:
    - scenario
    - channel
    - energy
    - noma
    - notebooks.slot_solvers
    outs:
    - figures/slot_solvers.png:
        cache: false
    - figures/slot_solvers.csv:
        cache: false
  planning:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/planning.py -o results/paper/notebooks/planning.src.ipynb
      && papermill results/paper/notebooks/planning.src.ipynb results/paper/notebooks/planning.ipynb -k python3 --cwd notebooks
      --no-progress-bar -p params_path ../params.yaml -p out_png ../figures/planning.png -p out_csv ../figures/planning.csv
    deps:
    - notebooks/planning.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning/__init__.py
    - aisle/learning/agents.py
    - aisle/learning/env.py
    - aisle/learning/expert.py
    - aisle/learning/log.py
    - aisle/learning/loop.py
    - aisle/learning/networks.py
    - aisle/learning/replay.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/planning/__init__.py
    - aisle/planning/kernels.py
    - aisle/planning/planner.py
    - aisle/results.py
    - aisle/schemes.py
    - aisle/slot/__init__.py
    - aisle/slot/kernels.py
    - aisle/slot/pool.py
    - aisle/slot/position.py
    - aisle/slot/power.py
    - aisle/slot/run.py
    - aisle/solvers/__init__.py
    - aisle/solvers/chain.py
    - aisle/solvers/compiled.py
    - aisle/sources.py
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - learning
    - planning
    outs:
    - figures/planning.png:
        cache: false
    - figures/planning.csv:
        cache: false
  expert:
    cmd: aisle experiments expert --profile paper --out results/paper/expert --quiet
    deps:
    - aisle/__init__.py
    - aisle/cli.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/compare.py
    - aisle/experiments/executor.py
    - aisle/experiments/pipeline.py
    - aisle/experiments/points.py
    - aisle/experiments/runner.py
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning/__init__.py
    - aisle/learning/agents.py
    - aisle/learning/env.py
    - aisle/learning/expert.py
    - aisle/learning/log.py
    - aisle/learning/loop.py
    - aisle/learning/networks.py
    - aisle/learning/replay.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/planning/__init__.py
    - aisle/planning/kernels.py
    - aisle/planning/planner.py
    - aisle/results.py
    - aisle/schemes.py
    - aisle/slot/__init__.py
    - aisle/slot/kernels.py
    - aisle/slot/pool.py
    - aisle/slot/position.py
    - aisle/slot/power.py
    - aisle/slot/run.py
    - aisle/solvers/__init__.py
    - aisle/solvers/chain.py
    - aisle/solvers/compiled.py
    - aisle/sources.py
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - learning
    - planning
    - experiments
    - figures
    outs:
    - results/paper/expert:
        persist: true
  runs:
    cmd: aisle experiments runs --profile paper --expert results/paper/expert --out results/paper/runs --quiet
    deps:
    - results/paper/expert
    - aisle/__init__.py
    - aisle/cli.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/compare.py
    - aisle/experiments/executor.py
    - aisle/experiments/pipeline.py
    - aisle/experiments/points.py
    - aisle/experiments/runner.py
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning/__init__.py
    - aisle/learning/agents.py
    - aisle/learning/env.py
    - aisle/learning/expert.py
    - aisle/learning/log.py
    - aisle/learning/loop.py
    - aisle/learning/networks.py
    - aisle/learning/replay.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/planning/__init__.py
    - aisle/planning/kernels.py
    - aisle/planning/planner.py
    - aisle/results.py
    - aisle/schemes.py
    - aisle/slot/__init__.py
    - aisle/slot/kernels.py
    - aisle/slot/pool.py
    - aisle/slot/position.py
    - aisle/slot/power.py
    - aisle/slot/run.py
    - aisle/solvers/__init__.py
    - aisle/solvers/chain.py
    - aisle/solvers/compiled.py
    - aisle/sources.py
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - learning
    - planning
    - experiments
    - figures
    outs:
    - results/paper/runs:
        persist: true
  fig4_dataset_size:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/fig4_dataset_size.py -o results/paper/notebooks/fig4_dataset_size.src.ipynb
      && papermill results/paper/notebooks/fig4_dataset_size.src.ipynb results/paper/notebooks/fig4_dataset_size.ipynb -k
      python3 --cwd notebooks --no-progress-bar -p params_path ../params.yaml -p profile paper -p runs_dir ../results/paper/runs
      -p out_dir ../figures
    deps:
    - notebooks/fig4_dataset_size.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/experiments/points.py
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning/__init__.py
    - aisle/learning/log.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig4_dataset_size
    outs:
    - figures/fig4_dataset_size.png:
        cache: false
    - figures/fig4_dataset_size.pdf:
        cache: false
    - figures/fig4_dataset_size.csv:
        cache: false
    - figures/fig4_dataset_size_plot.csv:
        cache: false
    metrics:
    - figures/fig4_dataset_size.json:
        cache: false
  fig5_6_elements:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/fig5_6_elements.py -o results/paper/notebooks/fig5_6_elements.src.ipynb
      && papermill results/paper/notebooks/fig5_6_elements.src.ipynb results/paper/notebooks/fig5_6_elements.ipynb -k python3
      --cwd notebooks --no-progress-bar -p params_path ../params.yaml -p profile paper -p runs_dir ../results/paper/runs -p
      out_dir ../figures
    deps:
    - notebooks/fig5_6_elements.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/files.py
    - aisle/learning/__init__.py
    - aisle/learning/log.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/results.py
    - results/paper/runs
    params:
    - figures.fig5_6_elements
    outs:
    - figures/fig5_6_elements.png:
        cache: false
    - figures/fig5_6_elements.pdf:
        cache: false
    - figures/fig5_6_elements.csv:
        cache: false
    - figures/fig5_6_elements_plot.csv:
        cache: false
    - figures/fig5_6_elements_throughput_plot.csv:
        cache: false
    metrics:
    - figures/fig5_6_elements.json:
        cache: false
  fig7_power:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/fig7_power.py -o results/paper/notebooks/fig7_power.src.ipynb
      && papermill results/paper/notebooks/fig7_power.src.ipynb results/paper/notebooks/fig7_power.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile paper -p runs_dir ../results/paper/runs -p out_dir
      ../figures
    deps:
    - notebooks/fig7_power.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/files.py
    - aisle/learning/__init__.py
    - aisle/learning/log.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/results.py
    - results/paper/runs
    params:
    - figures.fig7_power
    outs:
    - figures/fig7_power.png:
        cache: false
    - figures/fig7_power.pdf:
        cache: false
    - figures/fig7_power.csv:
        cache: false
    - figures/fig7_power_plot.csv:
        cache: false
    metrics:
    - figures/fig7_power.json:
        cache: false
  fig8_slots:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/fig8_slots.py -o results/paper/notebooks/fig8_slots.src.ipynb
      && papermill results/paper/notebooks/fig8_slots.src.ipynb results/paper/notebooks/fig8_slots.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile paper -p runs_dir ../results/paper/runs -p out_dir
      ../figures
    deps:
    - notebooks/fig8_slots.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/files.py
    - aisle/learning/__init__.py
    - aisle/learning/log.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/results.py
    - results/paper/runs
    params:
    - figures.fig8_slots
    outs:
    - figures/fig8_slots.png:
        cache: false
    - figures/fig8_slots.pdf:
        cache: false
    - figures/fig8_slots.csv:
        cache: false
    - figures/fig8_slots_plot.csv:
        cache: false
    metrics:
    - figures/fig8_slots.json:
        cache: false
  fig9_start:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/fig9_start.py -o results/paper/notebooks/fig9_start.src.ipynb
      && papermill results/paper/notebooks/fig9_start.src.ipynb results/paper/notebooks/fig9_start.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile paper -p runs_dir ../results/paper/runs -p out_dir
      ../figures
    deps:
    - notebooks/fig9_start.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/files.py
    - aisle/learning/__init__.py
    - aisle/learning/log.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/results.py
    - results/paper/runs
    params:
    - figures.fig9_start
    outs:
    - figures/fig9_start.png:
        cache: false
    - figures/fig9_start.pdf:
        cache: false
    - figures/fig9_start.csv:
        cache: false
    metrics:
    - figures/fig9_start.json:
        cache: false
  trajectories:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/trajectories.py -o results/paper/notebooks/trajectories.src.ipynb
      && papermill results/paper/notebooks/trajectories.src.ipynb results/paper/notebooks/trajectories.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile paper -p runs_dir ../results/paper/runs -p out_dir
      ../figures
    deps:
    - notebooks/trajectories.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/experiments/points.py
    - aisle/files.py
    - aisle/identity.py
    - aisle/learning/__init__.py
    - aisle/learning/log.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.trajectories
    outs:
    - figures/trajectories.png:
        cache: false
    - figures/trajectories.pdf:
        cache: false
    - figures/trajectories.csv:
        cache: false
    metrics:
    - figures/trajectories.json:
        cache: false
  qos:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/qos.py -o results/paper/notebooks/qos.src.ipynb
      && papermill results/paper/notebooks/qos.src.ipynb results/paper/notebooks/qos.ipynb -k python3 --cwd notebooks --no-progress-bar
      -p params_path ../params.yaml -p profile paper -p runs_dir ../results/paper/runs -p out_dir ../figures
    deps:
    - notebooks/qos.py
    - aisle/__init__.py
    - aisle/analysis/__init__.py
    - aisle/analysis/maps.py
    - aisle/analysis/plots.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/figures.py
    - aisle/files.py
    - aisle/learning/__init__.py
    - aisle/learning/log.py
    - aisle/model/__init__.py
    - aisle/model/associations.py
    - aisle/model/channel.py
    - aisle/model/energy.py
    - aisle/model/episode.py
    - aisle/model/noma.py
    - aisle/model/verify.py
    - aisle/results.py
    - results/paper/runs
    params:
    - figures.qos
    outs:
    - figures/qos.png:
        cache: false
    - figures/qos.pdf:
        cache: false
    - figures/qos.csv:
        cache: false
    metrics:
    - figures/qos.json:
        cache: false
  claims:
    cmd: mkdir -p results/paper/notebooks && jupytext --quiet --to notebook notebooks/claims.py -o results/paper/notebooks/claims.src.ipynb
      && papermill results/paper/notebooks/claims.src.ipynb results/paper/notebooks/claims.ipynb -k python3 --cwd notebooks
      --no-progress-bar -p params_path ../params.yaml -p profile paper -p out_dir ../figures
    deps:
    - notebooks/claims.py
    - aisle/__init__.py
    - aisle/config/__init__.py
    - aisle/config/fields.py
    - aisle/config/learning.py
    - aisle/config/loading.py
    - aisle/config/planning.py
    - aisle/config/scenario.py
    - aisle/config/schemes.py
    - aisle/config/solver.py
    - aisle/experiments/__init__.py
    - aisle/experiments/claims.py
    - figures/fig4_dataset_size.csv
    - figures/fig4_dataset_size.json
    - figures/fig5_6_elements.csv
    - figures/fig5_6_elements.json
    - figures/fig7_power.csv
    - figures/fig7_power.json
    - figures/fig8_slots.csv
    - figures/fig8_slots.json
    - figures/fig9_start.csv
    - figures/fig9_start.json
    - figures/trajectories.csv
    - figures/trajectories.json
    - figures/qos.csv
    - figures/qos.json
    outs:
    - figures/claims.md:
        cache: false
    - figures/claims.csv:
        cache: false
    - figures/claims.json:
        cache: false
plots:
- figures/fig4_dataset_size_plot.csv:
    x: episode
    title: 'Fig. 4: total EE per training episode'
    template: linear
- figures/fig5_6_elements_plot.csv:
    x: x
    title: 'Fig. 5: total EE against elements'
    template: linear
- figures/fig5_6_elements_throughput_plot.csv:
    x: x
    title: 'Fig. 6: average effective throughput against elements'
    template: linear
- figures/fig7_power_plot.csv:
    x: x
    title: 'Fig. 7: total EE against p_max'
    template: linear
- figures/fig8_slots_plot.csv:
    x: x
    title: 'Fig. 8: total EE against T'
    template: linear
