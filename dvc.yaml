# dvc.yaml: the paper profile's pipeline. Written by `aisle experiments pipeline`
# (aisle/experiments/pipeline.py): edit that, not this file.
stages:
  scenario:
    cmd: python -m aisle.experiments.notebook scenario results/paper/notebooks/scenario.ipynb -p params_path ../params.yaml
      -p grid_n ${notebooks.scenario.grid_n} -p altitude_m ${notebooks.scenario.altitude_m} -p out_png ../figures/scenario.png
    deps:
    - notebooks/scenario.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/identity.py
    - aisle/model
    - aisle/numeric.py
    - aisle/sources.py
    params:
    - scenario
    - channel
    - energy
    - notebooks.scenario
    outs:
    - figures/scenario.png:
        cache: false
    - figures/scenario.pdf:
        cache: false
  slot_solvers:
    cmd: python -m aisle.experiments.notebook slot_solvers results/paper/notebooks/slot_solvers.ipynb -p params_path ../params.yaml
      -p seed ${notebooks.slot_solvers.seed} -p n_p2_states ${notebooks.slot_solvers.n_p2_states} -p n_p3_states ${notebooks.slot_solvers.n_p3_states}
      -p out_png ../figures/slot_solvers.png -p out_csv ../figures/slot_solvers.csv
    deps:
    - notebooks/slot_solvers.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/identity.py
    - aisle/model
    - aisle/numeric.py
    - aisle/slot
    - aisle/solvers
    - aisle/sources.py
    params:
    - scenario
    - channel
    - energy
    - noma
    - notebooks.slot_solvers
    outs:
    - figures/slot_solvers.png:
        cache: false
    - figures/slot_solvers.pdf:
        cache: false
    - figures/slot_solvers.csv:
        cache: false
  planning:
    cmd: python -m aisle.experiments.notebook planning results/paper/notebooks/planning.ipynb -p params_path ../params.yaml
      -p out_png ../figures/planning.png -p out_csv ../figures/planning.csv
    deps:
    - notebooks/planning.py
    - aisle/__init__.py
    - aisle/analysis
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
    - learning
    - planning
    outs:
    - figures/planning.png:
        cache: false
    - figures/planning.pdf:
        cache: false
    - figures/planning.csv:
        cache: false
  expert:
    cmd: aisle experiments expert --profile paper --out results/paper/expert --quiet
    deps: &id001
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
    - learning
    - planning
    - experiments
    - figures
    outs:
    - results/paper/runs:
        persist: true
  fig4_dataset_size.as-printed:
    cmd: python -m aisle.experiments.notebook fig4_dataset_size results/paper/notebooks/fig4_dataset_size.as-printed.ipynb
      -p params_path ../params.yaml -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/fig4_dataset_size.py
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
    - results/paper/runs
    params:
    - figures.fig4_dataset_size
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/fig4_dataset_size.png:
        cache: false
    - figures/as-printed/fig4_dataset_size.pdf:
        cache: false
    - figures/as-printed/fig4_dataset_size.csv:
        cache: false
    metrics:
    - figures/as-printed/fig4_dataset_size.json:
        cache: false
  fig5_6_elements.as-printed:
    cmd: python -m aisle.experiments.notebook fig5_6_elements results/paper/notebooks/fig5_6_elements.as-printed.ipynb -p
      params_path ../params.yaml -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/fig5_6_elements.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig5_6_elements
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/fig5_6_elements.png:
        cache: false
    - figures/as-printed/fig5_6_elements.pdf:
        cache: false
    - figures/as-printed/fig5_6_elements.csv:
        cache: false
    metrics:
    - figures/as-printed/fig5_6_elements.json:
        cache: false
  fig7_power.as-printed:
    cmd: python -m aisle.experiments.notebook fig7_power results/paper/notebooks/fig7_power.as-printed.ipynb -p params_path
      ../params.yaml -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/fig7_power.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig7_power
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/fig7_power.png:
        cache: false
    - figures/as-printed/fig7_power.pdf:
        cache: false
    - figures/as-printed/fig7_power.csv:
        cache: false
    metrics:
    - figures/as-printed/fig7_power.json:
        cache: false
  fig8_slots.as-printed:
    cmd: python -m aisle.experiments.notebook fig8_slots results/paper/notebooks/fig8_slots.as-printed.ipynb -p params_path
      ../params.yaml -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/fig8_slots.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig8_slots
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/fig8_slots.png:
        cache: false
    - figures/as-printed/fig8_slots.pdf:
        cache: false
    - figures/as-printed/fig8_slots.csv:
        cache: false
    metrics:
    - figures/as-printed/fig8_slots.json:
        cache: false
  fig9_start.as-printed:
    cmd: python -m aisle.experiments.notebook fig9_start results/paper/notebooks/fig9_start.as-printed.ipynb -p params_path
      ../params.yaml -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/fig9_start.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig9_start
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/fig9_start.png:
        cache: false
    - figures/as-printed/fig9_start.pdf:
        cache: false
    - figures/as-printed/fig9_start.csv:
        cache: false
    metrics:
    - figures/as-printed/fig9_start.json:
        cache: false
  trajectories.as-printed:
    cmd: python -m aisle.experiments.notebook trajectories results/paper/notebooks/trajectories.as-printed.ipynb -p params_path
      ../params.yaml -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/trajectories.py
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
    - results/paper/runs
    params:
    - figures.trajectories
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/trajectories.png:
        cache: false
    - figures/as-printed/trajectories.pdf:
        cache: false
    - figures/as-printed/trajectories.csv:
        cache: false
    metrics:
    - figures/as-printed/trajectories.json:
        cache: false
  qos.as-printed:
    cmd: python -m aisle.experiments.notebook qos results/paper/notebooks/qos.as-printed.ipynb -p params_path ../params.yaml
      -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/qos.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.qos
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/qos.png:
        cache: false
    - figures/as-printed/qos.pdf:
        cache: false
    - figures/as-printed/qos.csv:
        cache: false
    metrics:
    - figures/as-printed/qos.json:
        cache: false
  fading.as-printed:
    cmd: python -m aisle.experiments.notebook fading results/paper/notebooks/fading.as-printed.ipynb -p params_path ../params.yaml
      -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/fading.py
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
    - results/paper/runs
    params:
    - notebooks.fading
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/fading.png:
        cache: false
    - figures/as-printed/fading.pdf:
        cache: false
    - figures/as-printed/fading.csv:
        cache: false
    metrics:
    - figures/as-printed/fading.json:
        cache: false
  near_field.as-printed:
    cmd: python -m aisle.experiments.notebook near_field results/paper/notebooks/near_field.as-printed.ipynb -p params_path
      ../params.yaml -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/near_field.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.trajectories
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/near_field.png:
        cache: false
    - figures/as-printed/near_field.pdf:
        cache: false
    - figures/as-printed/near_field.csv:
        cache: false
    - figures/as-printed/near_field_slots.csv:
        cache: false
    metrics:
    - figures/as-printed/near_field.json:
        cache: false
  layouts.as-printed:
    cmd: python -m aisle.experiments.notebook layouts results/paper/notebooks/layouts.as-printed.ipynb -p params_path ../params.yaml
      -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/layouts.py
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
    - results/paper/runs
    params:
    - figures.layouts
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/layouts.png:
        cache: false
    - figures/as-printed/layouts.pdf:
        cache: false
    - figures/as-printed/layouts.csv:
        cache: false
    - figures/as-printed/layouts_claims.csv:
        cache: false
    metrics:
    - figures/as-printed/layouts.json:
        cache: false
  settling.as-printed:
    cmd: python -m aisle.experiments.notebook settling results/paper/notebooks/settling.as-printed.ipynb -p params_path ../params.yaml
      -p profile paper -p reading as-printed -p runs_dir ../results/paper/runs -p out_dir ../figures/as-printed
    deps:
    - notebooks/settling.py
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
    - results/paper/runs
    params:
    - figures.settling
    - experiments.readings.as-printed
    outs:
    - figures/as-printed/settling.png:
        cache: false
    - figures/as-printed/settling.pdf:
        cache: false
    - figures/as-printed/settling.csv:
        cache: false
    - figures/as-printed/settling_curves.csv:
        cache: false
    metrics:
    - figures/as-printed/settling.json:
        cache: false
  fig4_dataset_size.free-space:
    cmd: python -m aisle.experiments.notebook fig4_dataset_size results/paper/notebooks/fig4_dataset_size.free-space.ipynb
      -p params_path ../params.yaml -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/fig4_dataset_size.py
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
    - results/paper/runs
    params:
    - figures.fig4_dataset_size
    - experiments.readings.free-space
    outs:
    - figures/free-space/fig4_dataset_size.png:
        cache: false
    - figures/free-space/fig4_dataset_size.pdf:
        cache: false
    - figures/free-space/fig4_dataset_size.csv:
        cache: false
    metrics:
    - figures/free-space/fig4_dataset_size.json:
        cache: false
  fig5_6_elements.free-space:
    cmd: python -m aisle.experiments.notebook fig5_6_elements results/paper/notebooks/fig5_6_elements.free-space.ipynb -p
      params_path ../params.yaml -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/fig5_6_elements.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig5_6_elements
    - experiments.readings.free-space
    outs:
    - figures/free-space/fig5_6_elements.png:
        cache: false
    - figures/free-space/fig5_6_elements.pdf:
        cache: false
    - figures/free-space/fig5_6_elements.csv:
        cache: false
    metrics:
    - figures/free-space/fig5_6_elements.json:
        cache: false
  fig7_power.free-space:
    cmd: python -m aisle.experiments.notebook fig7_power results/paper/notebooks/fig7_power.free-space.ipynb -p params_path
      ../params.yaml -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/fig7_power.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig7_power
    - experiments.readings.free-space
    outs:
    - figures/free-space/fig7_power.png:
        cache: false
    - figures/free-space/fig7_power.pdf:
        cache: false
    - figures/free-space/fig7_power.csv:
        cache: false
    metrics:
    - figures/free-space/fig7_power.json:
        cache: false
  fig8_slots.free-space:
    cmd: python -m aisle.experiments.notebook fig8_slots results/paper/notebooks/fig8_slots.free-space.ipynb -p params_path
      ../params.yaml -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/fig8_slots.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig8_slots
    - experiments.readings.free-space
    outs:
    - figures/free-space/fig8_slots.png:
        cache: false
    - figures/free-space/fig8_slots.pdf:
        cache: false
    - figures/free-space/fig8_slots.csv:
        cache: false
    metrics:
    - figures/free-space/fig8_slots.json:
        cache: false
  fig9_start.free-space:
    cmd: python -m aisle.experiments.notebook fig9_start results/paper/notebooks/fig9_start.free-space.ipynb -p params_path
      ../params.yaml -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/fig9_start.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.fig9_start
    - experiments.readings.free-space
    outs:
    - figures/free-space/fig9_start.png:
        cache: false
    - figures/free-space/fig9_start.pdf:
        cache: false
    - figures/free-space/fig9_start.csv:
        cache: false
    metrics:
    - figures/free-space/fig9_start.json:
        cache: false
  trajectories.free-space:
    cmd: python -m aisle.experiments.notebook trajectories results/paper/notebooks/trajectories.free-space.ipynb -p params_path
      ../params.yaml -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/trajectories.py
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
    - results/paper/runs
    params:
    - figures.trajectories
    - experiments.readings.free-space
    outs:
    - figures/free-space/trajectories.png:
        cache: false
    - figures/free-space/trajectories.pdf:
        cache: false
    - figures/free-space/trajectories.csv:
        cache: false
    metrics:
    - figures/free-space/trajectories.json:
        cache: false
  qos.free-space:
    cmd: python -m aisle.experiments.notebook qos results/paper/notebooks/qos.free-space.ipynb -p params_path ../params.yaml
      -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/qos.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.qos
    - experiments.readings.free-space
    outs:
    - figures/free-space/qos.png:
        cache: false
    - figures/free-space/qos.pdf:
        cache: false
    - figures/free-space/qos.csv:
        cache: false
    metrics:
    - figures/free-space/qos.json:
        cache: false
  fading.free-space:
    cmd: python -m aisle.experiments.notebook fading results/paper/notebooks/fading.free-space.ipynb -p params_path ../params.yaml
      -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/fading.py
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
    - results/paper/runs
    params:
    - notebooks.fading
    - experiments.readings.free-space
    outs:
    - figures/free-space/fading.png:
        cache: false
    - figures/free-space/fading.pdf:
        cache: false
    - figures/free-space/fading.csv:
        cache: false
    metrics:
    - figures/free-space/fading.json:
        cache: false
  near_field.free-space:
    cmd: python -m aisle.experiments.notebook near_field results/paper/notebooks/near_field.free-space.ipynb -p params_path
      ../params.yaml -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/near_field.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/files.py
    - aisle/learning
    - aisle/model
    - aisle/numeric.py
    - aisle/results.py
    - aisle/sources.py
    - results/paper/runs
    params:
    - figures.trajectories
    - experiments.readings.free-space
    outs:
    - figures/free-space/near_field.png:
        cache: false
    - figures/free-space/near_field.pdf:
        cache: false
    - figures/free-space/near_field.csv:
        cache: false
    - figures/free-space/near_field_slots.csv:
        cache: false
    metrics:
    - figures/free-space/near_field.json:
        cache: false
  layouts.free-space:
    cmd: python -m aisle.experiments.notebook layouts results/paper/notebooks/layouts.free-space.ipynb -p params_path ../params.yaml
      -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/layouts.py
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
    - results/paper/runs
    params:
    - figures.layouts
    - experiments.readings.free-space
    outs:
    - figures/free-space/layouts.png:
        cache: false
    - figures/free-space/layouts.pdf:
        cache: false
    - figures/free-space/layouts.csv:
        cache: false
    - figures/free-space/layouts_claims.csv:
        cache: false
    metrics:
    - figures/free-space/layouts.json:
        cache: false
  settling.free-space:
    cmd: python -m aisle.experiments.notebook settling results/paper/notebooks/settling.free-space.ipynb -p params_path ../params.yaml
      -p profile paper -p reading free-space -p runs_dir ../results/paper/runs -p out_dir ../figures/free-space
    deps:
    - notebooks/settling.py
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
    - results/paper/runs
    params:
    - figures.settling
    - experiments.readings.free-space
    outs:
    - figures/free-space/settling.png:
        cache: false
    - figures/free-space/settling.pdf:
        cache: false
    - figures/free-space/settling.csv:
        cache: false
    - figures/free-space/settling_curves.csv:
        cache: false
    metrics:
    - figures/free-space/settling.json:
        cache: false
  calibration_runs:
    cmd: aisle experiments runs --profile paper --study calibration --expert results/paper/expert --out results/paper/calibration
      --quiet
    deps: *id001
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - traversal
    - learning
    - planning
    - experiments
    - figures.calibration
    outs:
    - results/paper/calibration:
        persist: true
  calibration:
    cmd: python -m aisle.experiments.notebook calibration results/paper/notebooks/calibration.ipynb -p params_path ../params.yaml
      -p profile paper -p runs_dir ../results/paper/calibration -p out_dir ../figures
    deps:
    - notebooks/calibration.py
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
    - results/paper/calibration
    params:
    - figures.calibration
    - experiments.readings
    outs:
    - figures/calibration.png:
        cache: false
    - figures/calibration.pdf:
        cache: false
    - figures/calibration.csv:
        cache: false
    - figures/calibration_trap.csv:
        cache: false
    metrics:
    - figures/calibration.json:
        cache: false
  scale_expert:
    cmd: aisle experiments expert --profile paper --study scale --out results/paper/scale_expert --quiet
    deps: *id001
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - traversal
    - learning
    - planning
    - experiments
    - figures.scale
    outs:
    - results/paper/scale_expert:
        persist: true
  scale_runs:
    cmd: aisle experiments runs --profile paper --study scale --expert results/paper/scale_expert --out results/paper/scale
      --quiet
    deps:
    - results/paper/scale_expert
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
    - learning
    - planning
    - experiments
    - figures.scale
    outs:
    - results/paper/scale:
        persist: true
  scale.as-printed:
    cmd: python -m aisle.experiments.notebook scale results/paper/notebooks/scale.as-printed.ipynb -p params_path ../params.yaml
      -p profile paper -p reading as-printed -p runs_dir ../results/paper/scale -p out_dir ../figures/as-printed
    deps:
    - notebooks/scale.py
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
    - aisle/slot
    - aisle/solvers
    - aisle/sources.py
    - results/paper/scale
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - traversal
    - learning
    - planning
    - experiments.profiles
    - experiments.readings.as-printed
    - figures.scale
    outs:
    - figures/as-printed/scale.png:
        cache: false
    - figures/as-printed/scale.pdf:
        cache: false
    - figures/as-printed/scale.csv:
        cache: false
    - figures/as-printed/scale_gap.csv:
        cache: false
    - figures/as-printed/scale_cost.csv:
        cache: false
    - figures/as-printed/scale_growth.csv:
        cache: false
    - figures/as-printed/scale_claims.csv:
        cache: false
    metrics:
    - figures/as-printed/scale.json:
        cache: false
  scale.free-space:
    cmd: python -m aisle.experiments.notebook scale results/paper/notebooks/scale.free-space.ipynb -p params_path ../params.yaml
      -p profile paper -p reading free-space -p runs_dir ../results/paper/scale -p out_dir ../figures/free-space
    deps:
    - notebooks/scale.py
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
    - aisle/slot
    - aisle/solvers
    - aisle/sources.py
    - results/paper/scale
    params:
    - scenario
    - channel
    - energy
    - noma
    - metrics
    - traversal
    - learning
    - planning
    - experiments.profiles
    - experiments.readings.free-space
    - figures.scale
    outs:
    - figures/free-space/scale.png:
        cache: false
    - figures/free-space/scale.pdf:
        cache: false
    - figures/free-space/scale.csv:
        cache: false
    - figures/free-space/scale_gap.csv:
        cache: false
    - figures/free-space/scale_cost.csv:
        cache: false
    - figures/free-space/scale_growth.csv:
        cache: false
    - figures/free-space/scale_claims.csv:
        cache: false
    metrics:
    - figures/free-space/scale.json:
        cache: false
  claims:
    cmd: python -m aisle.experiments.notebook claims results/paper/notebooks/claims.ipynb -p params_path ../params.yaml -p
      profile paper -p out_dir ../figures
    deps:
    - notebooks/claims.py
    - aisle/__init__.py
    - aisle/analysis
    - aisle/config
    - aisle/experiments
    - aisle/identity.py
    - aisle/model
    - aisle/numeric.py
    - aisle/sources.py
    - figures/as-printed/fig4_dataset_size.csv
    - figures/as-printed/fig4_dataset_size.json
    - figures/as-printed/fig5_6_elements.csv
    - figures/as-printed/fig5_6_elements.json
    - figures/as-printed/fig7_power.csv
    - figures/as-printed/fig7_power.json
    - figures/as-printed/fig8_slots.csv
    - figures/as-printed/fig8_slots.json
    - figures/as-printed/fig9_start.csv
    - figures/as-printed/fig9_start.json
    - figures/as-printed/trajectories.csv
    - figures/as-printed/trajectories.json
    - figures/as-printed/qos.csv
    - figures/as-printed/qos.json
    - figures/as-printed/fading.csv
    - figures/as-printed/fading.json
    - figures/as-printed/near_field.csv
    - figures/as-printed/near_field.json
    - figures/as-printed/layouts.csv
    - figures/as-printed/layouts.json
    - figures/as-printed/settling.csv
    - figures/as-printed/settling.json
    - figures/free-space/fig4_dataset_size.csv
    - figures/free-space/fig4_dataset_size.json
    - figures/free-space/fig5_6_elements.csv
    - figures/free-space/fig5_6_elements.json
    - figures/free-space/fig7_power.csv
    - figures/free-space/fig7_power.json
    - figures/free-space/fig8_slots.csv
    - figures/free-space/fig8_slots.json
    - figures/free-space/fig9_start.csv
    - figures/free-space/fig9_start.json
    - figures/free-space/trajectories.csv
    - figures/free-space/trajectories.json
    - figures/free-space/qos.csv
    - figures/free-space/qos.json
    - figures/free-space/fading.csv
    - figures/free-space/fading.json
    - figures/free-space/near_field.csv
    - figures/free-space/near_field.json
    - figures/free-space/layouts.csv
    - figures/free-space/layouts.json
    - figures/free-space/settling.csv
    - figures/free-space/settling.json
    - figures/as-printed/scale.csv
    - figures/as-printed/scale.json
    - figures/as-printed/scale_claims.csv
    - figures/free-space/scale.csv
    - figures/free-space/scale.json
    - figures/free-space/scale_claims.csv
    params:
    - experiments.readings
    outs:
    - figures/as-printed/claims.md:
        cache: false
    - figures/as-printed/claims.csv:
        cache: false
    - figures/as-printed/claims.json:
        cache: false
    - figures/free-space/claims.md:
        cache: false
    - figures/free-space/claims.csv:
        cache: false
    - figures/free-space/claims.json:
        cache: false
    - figures/claims.md:
        cache: false
    - figures/claims.csv:
        cache: false
    - figures/claims.json:
        cache: false
plots:
- figures/scenario.png
- figures/slot_solvers.png
- figures/planning.png
- figures/as-printed/fig4_dataset_size.png
- figures/as-printed/fig5_6_elements.png
- figures/as-printed/fig7_power.png
- figures/as-printed/fig8_slots.png
- figures/as-printed/fig9_start.png
- figures/as-printed/trajectories.png
- figures/as-printed/qos.png
- figures/as-printed/fading.png
- figures/as-printed/near_field.png
- figures/as-printed/layouts.png
- figures/as-printed/settling.png
- figures/free-space/fig4_dataset_size.png
- figures/free-space/fig5_6_elements.png
- figures/free-space/fig7_power.png
- figures/free-space/fig8_slots.png
- figures/free-space/fig9_start.png
- figures/free-space/trajectories.png
- figures/free-space/qos.png
- figures/free-space/fading.png
- figures/free-space/near_field.png
- figures/free-space/layouts.png
- figures/free-space/settling.png
- figures/calibration.png
- figures/as-printed/scale.png
- figures/free-space/scale.png
