# quick/dvc.yaml: the quick profile's pipeline. Written by `aisle experiments pipeline`
# (aisle/experiments/pipeline.py): edit that, not this file.
vars:
- ../params.yaml
stages:
  expert:
    cmd: aisle experiments expert --profile quick --out results/quick/expert --quiet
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
    - results/quick/expert:
        persist: true
    wdir: ..
  runs:
    cmd: aisle experiments runs --profile quick --expert results/quick/expert --out results/quick/runs --quiet
    deps:
    - results/quick/expert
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
    - results/quick/runs:
        persist: true
    wdir: ..
  fig4_dataset_size.as-printed:
    cmd: python -m aisle.experiments.notebook fig4_dataset_size results/quick/notebooks/fig4_dataset_size.as-printed.ipynb
      -p params_path ../params.yaml -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.fig4_dataset_size
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/fig4_dataset_size.png:
        cache: false
    - figures/quick/as-printed/fig4_dataset_size.pdf:
        cache: false
    - figures/quick/as-printed/fig4_dataset_size.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/fig4_dataset_size.json:
        cache: false
    wdir: ..
  fig5_6_elements.as-printed:
    cmd: python -m aisle.experiments.notebook fig5_6_elements results/quick/notebooks/fig5_6_elements.as-printed.ipynb -p
      params_path ../params.yaml -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.fig5_6_elements
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/fig5_6_elements.png:
        cache: false
    - figures/quick/as-printed/fig5_6_elements.pdf:
        cache: false
    - figures/quick/as-printed/fig5_6_elements.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/fig5_6_elements.json:
        cache: false
    wdir: ..
  fig7_power.as-printed:
    cmd: python -m aisle.experiments.notebook fig7_power results/quick/notebooks/fig7_power.as-printed.ipynb -p params_path
      ../params.yaml -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.fig7_power
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/fig7_power.png:
        cache: false
    - figures/quick/as-printed/fig7_power.pdf:
        cache: false
    - figures/quick/as-printed/fig7_power.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/fig7_power.json:
        cache: false
    wdir: ..
  fig8_slots.as-printed:
    cmd: python -m aisle.experiments.notebook fig8_slots results/quick/notebooks/fig8_slots.as-printed.ipynb -p params_path
      ../params.yaml -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.fig8_slots
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/fig8_slots.png:
        cache: false
    - figures/quick/as-printed/fig8_slots.pdf:
        cache: false
    - figures/quick/as-printed/fig8_slots.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/fig8_slots.json:
        cache: false
    wdir: ..
  fig9_start.as-printed:
    cmd: python -m aisle.experiments.notebook fig9_start results/quick/notebooks/fig9_start.as-printed.ipynb -p params_path
      ../params.yaml -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.fig9_start
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/fig9_start.png:
        cache: false
    - figures/quick/as-printed/fig9_start.pdf:
        cache: false
    - figures/quick/as-printed/fig9_start.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/fig9_start.json:
        cache: false
    wdir: ..
  trajectories.as-printed:
    cmd: python -m aisle.experiments.notebook trajectories results/quick/notebooks/trajectories.as-printed.ipynb -p params_path
      ../params.yaml -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.trajectories
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/trajectories.png:
        cache: false
    - figures/quick/as-printed/trajectories.pdf:
        cache: false
    - figures/quick/as-printed/trajectories.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/trajectories.json:
        cache: false
    wdir: ..
  qos.as-printed:
    cmd: python -m aisle.experiments.notebook qos results/quick/notebooks/qos.as-printed.ipynb -p params_path ../params.yaml
      -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.qos
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/qos.png:
        cache: false
    - figures/quick/as-printed/qos.pdf:
        cache: false
    - figures/quick/as-printed/qos.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/qos.json:
        cache: false
    wdir: ..
  fading.as-printed:
    cmd: python -m aisle.experiments.notebook fading results/quick/notebooks/fading.as-printed.ipynb -p params_path ../params.yaml
      -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - notebooks.fading
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/fading.png:
        cache: false
    - figures/quick/as-printed/fading.pdf:
        cache: false
    - figures/quick/as-printed/fading.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/fading.json:
        cache: false
    wdir: ..
  near_field.as-printed:
    cmd: python -m aisle.experiments.notebook near_field results/quick/notebooks/near_field.as-printed.ipynb -p params_path
      ../params.yaml -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.trajectories
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/near_field.png:
        cache: false
    - figures/quick/as-printed/near_field.pdf:
        cache: false
    - figures/quick/as-printed/near_field.csv:
        cache: false
    - figures/quick/as-printed/near_field_slots.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/near_field.json:
        cache: false
    wdir: ..
  layouts.as-printed:
    cmd: python -m aisle.experiments.notebook layouts results/quick/notebooks/layouts.as-printed.ipynb -p params_path ../params.yaml
      -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.layouts
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/layouts.png:
        cache: false
    - figures/quick/as-printed/layouts.pdf:
        cache: false
    - figures/quick/as-printed/layouts.csv:
        cache: false
    - figures/quick/as-printed/layouts_claims.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/layouts.json:
        cache: false
    wdir: ..
  settling.as-printed:
    cmd: python -m aisle.experiments.notebook settling results/quick/notebooks/settling.as-printed.ipynb -p params_path ../params.yaml
      -p profile quick -p reading as-printed -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/as-printed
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
    - results/quick/runs
    params:
    - figures.settling
    - experiments.readings.as-printed
    outs:
    - figures/quick/as-printed/settling.png:
        cache: false
    - figures/quick/as-printed/settling.pdf:
        cache: false
    - figures/quick/as-printed/settling.csv:
        cache: false
    - figures/quick/as-printed/settling_curves.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/settling.json:
        cache: false
    wdir: ..
  fig4_dataset_size.free-space:
    cmd: python -m aisle.experiments.notebook fig4_dataset_size results/quick/notebooks/fig4_dataset_size.free-space.ipynb
      -p params_path ../params.yaml -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.fig4_dataset_size
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/fig4_dataset_size.png:
        cache: false
    - figures/quick/free-space/fig4_dataset_size.pdf:
        cache: false
    - figures/quick/free-space/fig4_dataset_size.csv:
        cache: false
    metrics:
    - figures/quick/free-space/fig4_dataset_size.json:
        cache: false
    wdir: ..
  fig5_6_elements.free-space:
    cmd: python -m aisle.experiments.notebook fig5_6_elements results/quick/notebooks/fig5_6_elements.free-space.ipynb -p
      params_path ../params.yaml -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.fig5_6_elements
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/fig5_6_elements.png:
        cache: false
    - figures/quick/free-space/fig5_6_elements.pdf:
        cache: false
    - figures/quick/free-space/fig5_6_elements.csv:
        cache: false
    metrics:
    - figures/quick/free-space/fig5_6_elements.json:
        cache: false
    wdir: ..
  fig7_power.free-space:
    cmd: python -m aisle.experiments.notebook fig7_power results/quick/notebooks/fig7_power.free-space.ipynb -p params_path
      ../params.yaml -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.fig7_power
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/fig7_power.png:
        cache: false
    - figures/quick/free-space/fig7_power.pdf:
        cache: false
    - figures/quick/free-space/fig7_power.csv:
        cache: false
    metrics:
    - figures/quick/free-space/fig7_power.json:
        cache: false
    wdir: ..
  fig8_slots.free-space:
    cmd: python -m aisle.experiments.notebook fig8_slots results/quick/notebooks/fig8_slots.free-space.ipynb -p params_path
      ../params.yaml -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.fig8_slots
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/fig8_slots.png:
        cache: false
    - figures/quick/free-space/fig8_slots.pdf:
        cache: false
    - figures/quick/free-space/fig8_slots.csv:
        cache: false
    metrics:
    - figures/quick/free-space/fig8_slots.json:
        cache: false
    wdir: ..
  fig9_start.free-space:
    cmd: python -m aisle.experiments.notebook fig9_start results/quick/notebooks/fig9_start.free-space.ipynb -p params_path
      ../params.yaml -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.fig9_start
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/fig9_start.png:
        cache: false
    - figures/quick/free-space/fig9_start.pdf:
        cache: false
    - figures/quick/free-space/fig9_start.csv:
        cache: false
    metrics:
    - figures/quick/free-space/fig9_start.json:
        cache: false
    wdir: ..
  trajectories.free-space:
    cmd: python -m aisle.experiments.notebook trajectories results/quick/notebooks/trajectories.free-space.ipynb -p params_path
      ../params.yaml -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.trajectories
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/trajectories.png:
        cache: false
    - figures/quick/free-space/trajectories.pdf:
        cache: false
    - figures/quick/free-space/trajectories.csv:
        cache: false
    metrics:
    - figures/quick/free-space/trajectories.json:
        cache: false
    wdir: ..
  qos.free-space:
    cmd: python -m aisle.experiments.notebook qos results/quick/notebooks/qos.free-space.ipynb -p params_path ../params.yaml
      -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.qos
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/qos.png:
        cache: false
    - figures/quick/free-space/qos.pdf:
        cache: false
    - figures/quick/free-space/qos.csv:
        cache: false
    metrics:
    - figures/quick/free-space/qos.json:
        cache: false
    wdir: ..
  fading.free-space:
    cmd: python -m aisle.experiments.notebook fading results/quick/notebooks/fading.free-space.ipynb -p params_path ../params.yaml
      -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - notebooks.fading
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/fading.png:
        cache: false
    - figures/quick/free-space/fading.pdf:
        cache: false
    - figures/quick/free-space/fading.csv:
        cache: false
    metrics:
    - figures/quick/free-space/fading.json:
        cache: false
    wdir: ..
  near_field.free-space:
    cmd: python -m aisle.experiments.notebook near_field results/quick/notebooks/near_field.free-space.ipynb -p params_path
      ../params.yaml -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.trajectories
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/near_field.png:
        cache: false
    - figures/quick/free-space/near_field.pdf:
        cache: false
    - figures/quick/free-space/near_field.csv:
        cache: false
    - figures/quick/free-space/near_field_slots.csv:
        cache: false
    metrics:
    - figures/quick/free-space/near_field.json:
        cache: false
    wdir: ..
  layouts.free-space:
    cmd: python -m aisle.experiments.notebook layouts results/quick/notebooks/layouts.free-space.ipynb -p params_path ../params.yaml
      -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.layouts
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/layouts.png:
        cache: false
    - figures/quick/free-space/layouts.pdf:
        cache: false
    - figures/quick/free-space/layouts.csv:
        cache: false
    - figures/quick/free-space/layouts_claims.csv:
        cache: false
    metrics:
    - figures/quick/free-space/layouts.json:
        cache: false
    wdir: ..
  settling.free-space:
    cmd: python -m aisle.experiments.notebook settling results/quick/notebooks/settling.free-space.ipynb -p params_path ../params.yaml
      -p profile quick -p reading free-space -p runs_dir ../results/quick/runs -p out_dir ../figures/quick/free-space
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
    - results/quick/runs
    params:
    - figures.settling
    - experiments.readings.free-space
    outs:
    - figures/quick/free-space/settling.png:
        cache: false
    - figures/quick/free-space/settling.pdf:
        cache: false
    - figures/quick/free-space/settling.csv:
        cache: false
    - figures/quick/free-space/settling_curves.csv:
        cache: false
    metrics:
    - figures/quick/free-space/settling.json:
        cache: false
    wdir: ..
  calibration_runs:
    cmd: aisle experiments runs --profile quick --study calibration --expert results/quick/expert --out results/quick/calibration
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
    - results/quick/calibration:
        persist: true
    wdir: ..
  calibration:
    cmd: python -m aisle.experiments.notebook calibration results/quick/notebooks/calibration.ipynb -p params_path ../params.yaml
      -p profile quick -p runs_dir ../results/quick/calibration -p out_dir ../figures/quick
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
    - results/quick/calibration
    params:
    - figures.calibration
    - experiments.readings
    outs:
    - figures/quick/calibration.png:
        cache: false
    - figures/quick/calibration.pdf:
        cache: false
    - figures/quick/calibration.csv:
        cache: false
    - figures/quick/calibration_trap.csv:
        cache: false
    metrics:
    - figures/quick/calibration.json:
        cache: false
    wdir: ..
  scale_expert:
    cmd: aisle experiments expert --profile quick --study scale --out results/quick/scale_expert --quiet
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
    - results/quick/scale_expert:
        persist: true
    wdir: ..
  scale_runs:
    cmd: aisle experiments runs --profile quick --study scale --expert results/quick/scale_expert --out results/quick/scale
      --quiet
    deps:
    - results/quick/scale_expert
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
    - results/quick/scale:
        persist: true
    wdir: ..
  scale.as-printed:
    cmd: python -m aisle.experiments.notebook scale results/quick/notebooks/scale.as-printed.ipynb -p params_path ../params.yaml
      -p profile quick -p reading as-printed -p runs_dir ../results/quick/scale -p out_dir ../figures/quick/as-printed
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
    - results/quick/scale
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
    - figures/quick/as-printed/scale.png:
        cache: false
    - figures/quick/as-printed/scale.pdf:
        cache: false
    - figures/quick/as-printed/scale.csv:
        cache: false
    - figures/quick/as-printed/scale_gap.csv:
        cache: false
    - figures/quick/as-printed/scale_cost.csv:
        cache: false
    - figures/quick/as-printed/scale_growth.csv:
        cache: false
    - figures/quick/as-printed/scale_claims.csv:
        cache: false
    metrics:
    - figures/quick/as-printed/scale.json:
        cache: false
    wdir: ..
  scale.free-space:
    cmd: python -m aisle.experiments.notebook scale results/quick/notebooks/scale.free-space.ipynb -p params_path ../params.yaml
      -p profile quick -p reading free-space -p runs_dir ../results/quick/scale -p out_dir ../figures/quick/free-space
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
    - results/quick/scale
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
    - figures/quick/free-space/scale.png:
        cache: false
    - figures/quick/free-space/scale.pdf:
        cache: false
    - figures/quick/free-space/scale.csv:
        cache: false
    - figures/quick/free-space/scale_gap.csv:
        cache: false
    - figures/quick/free-space/scale_cost.csv:
        cache: false
    - figures/quick/free-space/scale_growth.csv:
        cache: false
    - figures/quick/free-space/scale_claims.csv:
        cache: false
    metrics:
    - figures/quick/free-space/scale.json:
        cache: false
    wdir: ..
  claims:
    cmd: python -m aisle.experiments.notebook claims results/quick/notebooks/claims.ipynb -p params_path ../params.yaml -p
      profile quick -p out_dir ../figures/quick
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
    - figures/quick/as-printed/fig4_dataset_size.csv
    - figures/quick/as-printed/fig4_dataset_size.json
    - figures/quick/as-printed/fig5_6_elements.csv
    - figures/quick/as-printed/fig5_6_elements.json
    - figures/quick/as-printed/fig7_power.csv
    - figures/quick/as-printed/fig7_power.json
    - figures/quick/as-printed/fig8_slots.csv
    - figures/quick/as-printed/fig8_slots.json
    - figures/quick/as-printed/fig9_start.csv
    - figures/quick/as-printed/fig9_start.json
    - figures/quick/as-printed/trajectories.csv
    - figures/quick/as-printed/trajectories.json
    - figures/quick/as-printed/qos.csv
    - figures/quick/as-printed/qos.json
    - figures/quick/as-printed/fading.csv
    - figures/quick/as-printed/fading.json
    - figures/quick/as-printed/near_field.csv
    - figures/quick/as-printed/near_field.json
    - figures/quick/as-printed/layouts.csv
    - figures/quick/as-printed/layouts.json
    - figures/quick/as-printed/settling.csv
    - figures/quick/as-printed/settling.json
    - figures/quick/free-space/fig4_dataset_size.csv
    - figures/quick/free-space/fig4_dataset_size.json
    - figures/quick/free-space/fig5_6_elements.csv
    - figures/quick/free-space/fig5_6_elements.json
    - figures/quick/free-space/fig7_power.csv
    - figures/quick/free-space/fig7_power.json
    - figures/quick/free-space/fig8_slots.csv
    - figures/quick/free-space/fig8_slots.json
    - figures/quick/free-space/fig9_start.csv
    - figures/quick/free-space/fig9_start.json
    - figures/quick/free-space/trajectories.csv
    - figures/quick/free-space/trajectories.json
    - figures/quick/free-space/qos.csv
    - figures/quick/free-space/qos.json
    - figures/quick/free-space/fading.csv
    - figures/quick/free-space/fading.json
    - figures/quick/free-space/near_field.csv
    - figures/quick/free-space/near_field.json
    - figures/quick/free-space/layouts.csv
    - figures/quick/free-space/layouts.json
    - figures/quick/free-space/settling.csv
    - figures/quick/free-space/settling.json
    - figures/quick/as-printed/scale.csv
    - figures/quick/as-printed/scale.json
    - figures/quick/as-printed/scale_claims.csv
    - figures/quick/free-space/scale.csv
    - figures/quick/free-space/scale.json
    - figures/quick/free-space/scale_claims.csv
    params:
    - experiments.readings
    outs:
    - figures/quick/as-printed/claims.md:
        cache: false
    - figures/quick/as-printed/claims.csv:
        cache: false
    - figures/quick/as-printed/claims.json:
        cache: false
    - figures/quick/free-space/claims.md:
        cache: false
    - figures/quick/free-space/claims.csv:
        cache: false
    - figures/quick/free-space/claims.json:
        cache: false
    - figures/quick/claims.md:
        cache: false
    - figures/quick/claims.csv:
        cache: false
    - figures/quick/claims.json:
        cache: false
    wdir: ..
plots:
- ../figures/quick/as-printed/fig4_dataset_size.png
- ../figures/quick/as-printed/fig5_6_elements.png
- ../figures/quick/as-printed/fig7_power.png
- ../figures/quick/as-printed/fig8_slots.png
- ../figures/quick/as-printed/fig9_start.png
- ../figures/quick/as-printed/trajectories.png
- ../figures/quick/as-printed/qos.png
- ../figures/quick/as-printed/fading.png
- ../figures/quick/as-printed/near_field.png
- ../figures/quick/as-printed/layouts.png
- ../figures/quick/as-printed/settling.png
- ../figures/quick/free-space/fig4_dataset_size.png
- ../figures/quick/free-space/fig5_6_elements.png
- ../figures/quick/free-space/fig7_power.png
- ../figures/quick/free-space/fig8_slots.png
- ../figures/quick/free-space/fig9_start.png
- ../figures/quick/free-space/trajectories.png
- ../figures/quick/free-space/qos.png
- ../figures/quick/free-space/fading.png
- ../figures/quick/free-space/near_field.png
- ../figures/quick/free-space/layouts.png
- ../figures/quick/free-space/settling.png
- ../figures/quick/calibration.png
- ../figures/quick/as-printed/scale.png
- ../figures/quick/free-space/scale.png
