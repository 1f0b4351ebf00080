# quick/dvc.yaml: the quick profile's pipeline. Written by `aisle experiments pipeline`
# (aisle/experiments/pipeline.py): edit that, not this file.
vars:
- ../params.yaml
stages:
  expert:
    cmd: aisle experiments expert --profile quick --out results/quick/expert --quiet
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
    - results/quick/expert:
        persist: true
    wdir: ..
  runs:
    cmd: aisle experiments runs --profile quick --expert results/quick/expert --out results/quick/runs --quiet
    deps:
    - results/quick/expert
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
    - results/quick/runs:
        persist: true
    wdir: ..
  fig4_dataset_size:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/fig4_dataset_size.py -o results/quick/notebooks/fig4_dataset_size.src.ipynb
      && papermill results/quick/notebooks/fig4_dataset_size.src.ipynb results/quick/notebooks/fig4_dataset_size.ipynb -k
      python3 --cwd notebooks --no-progress-bar -p params_path ../params.yaml -p profile quick -p runs_dir ../results/quick/runs
      -p out_dir ../figures/quick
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
    - results/quick/runs
    params:
    - figures.fig4_dataset_size
    outs:
    - figures/quick/fig4_dataset_size.png:
        cache: false
    - figures/quick/fig4_dataset_size.pdf:
        cache: false
    - figures/quick/fig4_dataset_size.csv:
        cache: false
    - figures/quick/fig4_dataset_size_plot.csv:
        cache: false
    metrics:
    - figures/quick/fig4_dataset_size.json:
        cache: false
    wdir: ..
  fig5_6_elements:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/fig5_6_elements.py -o results/quick/notebooks/fig5_6_elements.src.ipynb
      && papermill results/quick/notebooks/fig5_6_elements.src.ipynb results/quick/notebooks/fig5_6_elements.ipynb -k python3
      --cwd notebooks --no-progress-bar -p params_path ../params.yaml -p profile quick -p runs_dir ../results/quick/runs -p
      out_dir ../figures/quick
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
    - results/quick/runs
    params:
    - figures.fig5_6_elements
    outs:
    - figures/quick/fig5_6_elements.png:
        cache: false
    - figures/quick/fig5_6_elements.pdf:
        cache: false
    - figures/quick/fig5_6_elements.csv:
        cache: false
    - figures/quick/fig5_6_elements_plot.csv:
        cache: false
    - figures/quick/fig5_6_elements_throughput_plot.csv:
        cache: false
    metrics:
    - figures/quick/fig5_6_elements.json:
        cache: false
    wdir: ..
  fig7_power:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/fig7_power.py -o results/quick/notebooks/fig7_power.src.ipynb
      && papermill results/quick/notebooks/fig7_power.src.ipynb results/quick/notebooks/fig7_power.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile quick -p runs_dir ../results/quick/runs -p out_dir
      ../figures/quick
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
    - results/quick/runs
    params:
    - figures.fig7_power
    outs:
    - figures/quick/fig7_power.png:
        cache: false
    - figures/quick/fig7_power.pdf:
        cache: false
    - figures/quick/fig7_power.csv:
        cache: false
    - figures/quick/fig7_power_plot.csv:
        cache: false
    metrics:
    - figures/quick/fig7_power.json:
        cache: false
    wdir: ..
  fig8_slots:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/fig8_slots.py -o results/quick/notebooks/fig8_slots.src.ipynb
      && papermill results/quick/notebooks/fig8_slots.src.ipynb results/quick/notebooks/fig8_slots.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile quick -p runs_dir ../results/quick/runs -p out_dir
      ../figures/quick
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
    - results/quick/runs
    params:
    - figures.fig8_slots
    outs:
    - figures/quick/fig8_slots.png:
        cache: false
    - figures/quick/fig8_slots.pdf:
        cache: false
    - figures/quick/fig8_slots.csv:
        cache: false
    - figures/quick/fig8_slots_plot.csv:
        cache: false
    metrics:
    - figures/quick/fig8_slots.json:
        cache: false
    wdir: ..
  fig9_start:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/fig9_start.py -o results/quick/notebooks/fig9_start.src.ipynb
      && papermill results/quick/notebooks/fig9_start.src.ipynb results/quick/notebooks/fig9_start.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile quick -p runs_dir ../results/quick/runs -p out_dir
      ../figures/quick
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
    - results/quick/runs
    params:
    - figures.fig9_start
    outs:
    - figures/quick/fig9_start.png:
        cache: false
    - figures/quick/fig9_start.pdf:
        cache: false
    - figures/quick/fig9_start.csv:
        cache: false
    metrics:
    - figures/quick/fig9_start.json:
        cache: false
    wdir: ..
  trajectories:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/trajectories.py -o results/quick/notebooks/trajectories.src.ipynb
      && papermill results/quick/notebooks/trajectories.src.ipynb results/quick/notebooks/trajectories.ipynb -k python3 --cwd
      notebooks --no-progress-bar -p params_path ../params.yaml -p profile quick -p runs_dir ../results/quick/runs -p out_dir
      ../figures/quick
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
    - results/quick/runs
    params:
    - figures.trajectories
    outs:
    - figures/quick/trajectories.png:
        cache: false
    - figures/quick/trajectories.pdf:
        cache: false
    - figures/quick/trajectories.csv:
        cache: false
    metrics:
    - figures/quick/trajectories.json:
        cache: false
    wdir: ..
  qos:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/qos.py -o results/quick/notebooks/qos.src.ipynb
      && papermill results/quick/notebooks/qos.src.ipynb results/quick/notebooks/qos.ipynb -k python3 --cwd notebooks --no-progress-bar
      -p params_path ../params.yaml -p profile quick -p runs_dir ../results/quick/runs -p out_dir ../figures/quick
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
    - results/quick/runs
    params:
    - figures.qos
    outs:
    - figures/quick/qos.png:
        cache: false
    - figures/quick/qos.pdf:
        cache: false
    - figures/quick/qos.csv:
        cache: false
    metrics:
    - figures/quick/qos.json:
        cache: false
    wdir: ..
  claims:
    cmd: mkdir -p results/quick/notebooks && jupytext --quiet --to notebook notebooks/claims.py -o results/quick/notebooks/claims.src.ipynb
      && papermill results/quick/notebooks/claims.src.ipynb results/quick/notebooks/claims.ipynb -k python3 --cwd notebooks
      --no-progress-bar -p params_path ../params.yaml -p profile quick -p out_dir ../figures/quick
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
    - figures/quick/fig4_dataset_size.csv
    - figures/quick/fig4_dataset_size.json
    - figures/quick/fig5_6_elements.csv
    - figures/quick/fig5_6_elements.json
    - figures/quick/fig7_power.csv
    - figures/quick/fig7_power.json
    - figures/quick/fig8_slots.csv
    - figures/quick/fig8_slots.json
    - figures/quick/fig9_start.csv
    - figures/quick/fig9_start.json
    - figures/quick/trajectories.csv
    - figures/quick/trajectories.json
    - figures/quick/qos.csv
    - figures/quick/qos.json
    outs:
    - figures/quick/claims.md:
        cache: false
    - figures/quick/claims.csv:
        cache: false
    - figures/quick/claims.json:
        cache: false
    wdir: ..
plots:
- ../figures/quick/fig4_dataset_size_plot.csv:
    x: episode
    title: 'Fig. 4: total EE per training episode'
    template: linear
- ../figures/quick/fig5_6_elements_plot.csv:
    x: x
    title: 'Fig. 5: total EE against elements'
    template: linear
- ../figures/quick/fig5_6_elements_throughput_plot.csv:
    x: x
    title: 'Fig. 6: average effective throughput against elements'
    template: linear
- ../figures/quick/fig7_power_plot.csv:
    x: x
    title: 'Fig. 7: total EE against p_max'
    template: linear
- ../figures/quick/fig8_slots_plot.csv:
    x: x
    title: 'Fig. 8: total EE against T'
    template: linear
