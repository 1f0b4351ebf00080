# AISLE workbench parameters. Values and their sources: docs/model.md (the defaults).
# Units are named in the keys; dBm and dB appear only here, the code works in SI (W, m, s).
# Validate with `aisle params check params.yaml`.

scenario:
  area_m: [500.0, 500.0]        # x and y span [0, area_m[k]]
  n_users: 3                    # N
  users_seed: 7                 # users uniform in the area, z = 0, drawn from this seed
  users_xyz_m: null             # or an explicit list [[x, y, z], ...] (then n_users must match)
  irs_xyz_m: [[250.0, 250.0, 30.0], [250.0, 0.0, 30.0]]
  rows: 100                     # J_b, rows of each IRS (segmented among its users)
  cols: 100                     # J_I, columns of each IRS
  carrier_hz: 2.4e9             # f_c
  spacing_wavelengths: 0.5      # D_b = D_I, in carrier wavelengths
  start_xyz_m: [0.0, 0.0, 100.0]  # L_0 (C5)
  z_min_m: 50.0                 # C6
  z_max_m: 150.0                # C6
  v_max_mps: 20.0               # C4
  slot_s: 1.0                   # tau
  slots: 200                    # T
  p_max_dbm: 20.0               # C10
  noise_dbm: -80.0              # sigma^2

channel:
  beta: 1.0e-5                  # path gain at 1 m (linear)
  amplitude: 0.9                # IRS amplitude A
  rician_ug_db: 10.0            # gamma_UG
  rician_rg_db: 10.0            # gamma_RG
  pathloss_exp_ug: 2.5          # xi_UG
  pathloss_exp_rg: 2.5          # xi_RG

energy:
  model: paper                  # paper (eq. 15, speed floor v_min_mps) | exact (Zeng et al. 2019)
  eta: 1.0                      # power-amplifier factor
  v_min_mps: 5.0                # speed floor of the paper model
  p0_w: 79.86                   # blade profile power
  pi_w: 88.63                   # induced power in hover
  u_tip_mps: 120.0              # rotor tip speed
  v0_mps: 4.03                  # mean rotor induced velocity in hover
  d0: 0.6                       # fuselage drag ratio
  rho_kgpm3: 1.225              # air density
  solidity: 0.05                # rotor solidity
  rotor_area_m2: 0.503          # rotor disc area

noma:
  min_rate_bps_hz: 0.0          # per-user rate floor (0 = the paper)
  p3_method: optimal            # optimal: P3's optimum in closed form without a floor (all power to the strongest
                                # user), the penalty SCA with one | penalty_sca: the paper's method always

metrics:
  r_min_bps_hz: 1.0             # effective-throughput threshold R_min

traversal:                      # the association search of the expert, the upper bound and `planned`
  search: auto                  # exhaustive (all S^N) | local (coordinate ascent over users) | auto
                                #   (exhaustive while S^N <= 64, else local); docs/model.md, the traversal

learning:
  expert_sizes: [2000, 3000, 4000, 5000, 6000]  # Fig. 4 sweep, state-action pairs
  expert_pairs: 2000            # the dataset size a run uses: a prefix of the stored expert set
  expert_seed: 0                # random starts of the expert (traversal) episodes
  expert_dir: results/expert    # one expert file per scenario variant (aisle/learning/expert.py)
  workers: 2                    # processes for expert generation; its numbers do not depend on it
  episodes: 100                 # training episodes of every trained scheme (with settle_window: the least)
  settle_window: null           # train on until the last N greedy evaluations' total EE lie within settle_tol of their
  settle_every: 10              #   mean (relative; one greedy episode every settle_every episodes), or max_episodes;
  settle_tol: 0.01              #   null: exactly `episodes`, no evaluations (docs/model.md)
  max_episodes: 1000            # the cap when settling
  train_slots: null             # slots per training / expert episode (null: scenario.slots)
  train_start_xyz_m: null       # where training episodes start (null: scenario.start_xyz_m)
  time_feature: false           # append t/T to the state
  warm_start: true              # slots start from the last slot's order and powers (false: the paper's start)
  gamma: 0.99                   # discount factor
  batch: 32                     # minibatch; IQ-Learn: half expert, half online
  hidden: [64, 64]              # Q-network hidden widths (ELU)
  heads: auto                   # Q-network outputs: flat (one per joint action) | factored (one head of S per user,
                                #   and of M per move, summed) | auto (flat while S^N <= 64); docs/model.md
  reward_scale: 2.0             # reward = slot EE (bit/J/Hz) x this; TPS: sum rate x this / P_min
  checkpoint_every: 5           # episodes between checkpoints
  iq:                           # IQ-Learn (AISLE, FSD)
    loss: value_expert          # value_expert (expert half only) | value (over the mixed batch) | initial (eq. 18: (1-gamma) V(s0))
    temperature: 0.01           # soft-Q temperature alpha, fixed
    chi_c: 0.5                  # C of phi(x) = x - x^2/(4C), eq. (18)
    lr: 1.0e-4                  # Adam
    target: false               # bootstrap V(s') from a target network
    target_update: 4            # updates between target copies (when target is on)
    learn_start: null           # online transitions before learning (null: the expert size)
    online_capacity: null       # online replay size (null: the expert size, a constant ER)
  dqn:                          # DQN (TDQ) and double DQN (TPS)
    lr: 1.0e-4                  # Adam
    eps_start: 1.0              # epsilon-greedy, linear decay ...
    eps_end: 0.05
    eps_fraction: 0.5           # ... over this fraction of the training steps
    target_update: 500          # updates between target copies
    learn_start: 0              # online transitions before learning (replay holds the expert's)
    grad_clip: 10.0             # largest gradient norm
    climb_mps: 5.0              # vertical speed of the climb / descend moves
    loss: huber                 # TD loss: huber (smooth L1) | mse (CleanRL's)
    n_step: 1                   # returns over n steps before the bootstrap (1: one-step TD)
  ddpg:                         # DDPG (TDQ-DDPG, TDQ's continuous half): actions in [-1, 1]; lr, tau, noise and
                                #   policy_frequency CleanRL's DDPG defaults, widths and batch the other learners' 
    lr_actor: 3.0e-4            # Adam, actor
    lr_critic: 3.0e-4           # Adam, critic
    tau: 0.005                  # soft target update after every update
    noise_std: 0.1              # Gaussian exploration noise on the actor's output
    learn_start: 0              # uniform random steps before learning (replay holds the expert's)
    policy_frequency: 2         # critic updates per actor update
    hidden: [64, 64]            # actor and critic hidden widths (ReLU)
    motion: cartesian           # the actor's step: cartesian (tau V_max a, in the ball) | polar (heading pi a0, speed,
                                #   climb; west at both ends of a0): docs/model.md, TDQ-DDPG

  tuned:                        # per learned scheme, dotted overrides of this section: the tuning search's winners
                                #   (figures/tuning.csv and .json, `make tune`; the rule: docs/model.md, tuning);
                                #   AISLE's and FSD's own default won (every configuration within 1 % of the best)
    tdq: {dqn.n_step: 20, gamma: 0.95}
    tdq_ddpg: {ddpg.hidden: [128, 128], gamma: 0.9}
    tps: {dqn.n_step: 20, gamma: 0.9}

planning:                       # the trajectory-level scheme `planned` (aisle/planning.py)
  radius_m: 32.0                # radius of the fly-to-a-user-and-circle starts
  explore_iter: 12              # position steps each start gets in its first round
  rounds: 8                     # alternation rounds (associations, then positions) for the best start
  max_iter: 40                  # position steps per round
  tol: 1.0e-4                   # stop when a round gains less (relative total EE)

experiments:                    # the figure pipeline (aisle/experiments/, docs/pipeline.md)
  workers: 2                    # independent runs in parallel (joblib, loky processes)
  scheduler: null               # or a Dask scheduler address (also $AISLE_DASK_SCHEDULER): run on that cluster
  lockstep: 4                   # trainings of one scheme and size a worker steps together, their updates batched
                                #   (1: each alone); a training's numbers do not depend on it (docs/pipeline.md)
  profiles:                     # overrides of the parameters above, per profile
    paper: {}                   # the paper's sizes: dvc repro, make repro
    quick:                      # the whole pipeline in minutes: make quick (figures/quick/)
      scenario.slots: 40
      learning.expert_pairs: 160
      learning.episodes: 6
      learning.iq.learn_start: 40
      learning.settle_every: 3
      planning.explore_iter: 4
      planning.rounds: 3
  readings:                     # constants the paper leaves ambiguous: every figure is made under each (docs/model.md)
    as-printed:                 # beta as the paper prints it, "10^-5 W"
      channel.beta: 1.0e-5
    free-space:                 # the free-space path gain at 1 m at 2.4 GHz, (lambda / 4 pi)^2 = 1.0e-4 (docs/spec.md §1a)
      channel.beta: 1.0e-4

figures:                        # one section per figure: the schemes drawn, and each profile's sweep and seeds
                                # (default_seeds: the training seeds at the default point, drawn as a spread; the
                                #  claims' ordering at the default point compares their means with intervals)
  fig4_dataset_size:
    schemes: [aisle, fsd, tdq, tdq_ddpg, tps]
    line: upper_bound           # drawn as a line in every panel
    paper: {expert_pairs: [2000, 3000, 4000, 5000, 6000], seeds: [0], default_seeds: [0, 1, 2, 3, 4]}
    quick: {expert_pairs: [80, 160], seeds: [0], default_seeds: [0, 1, 2]}
  fig5_6_elements:
    schemes: [aisle, upper_bound, fsd, tdq, tdq_ddpg, tps, random, planned, circle, hover]
    paper: {elements: [50, 100, 150, 200, 250], seeds: [0], default_seeds: [0, 1, 2, 3, 4]}
    quick: {elements: [50, 100], seeds: [0], default_seeds: [0, 1, 2]}
  fig7_power:
    schemes: [aisle, upper_bound, fsd, tdq, tdq_ddpg, tps, random, planned, circle, hover]
    paper: {p_max_dbm: [20, 22, 24, 26, 28, 30], seeds: [0], default_seeds: [0, 1, 2, 3, 4]}
    quick: {p_max_dbm: [20, 30], seeds: [0], default_seeds: [0, 1, 2]}
  fig8_slots:                   # agents trained at the profile's T, evaluated over T slots (no time in the state)
    schemes: [aisle, upper_bound, fsd, tdq, tdq_ddpg, tps, random, planned, circle, hover]
    paper: {slots: [200, 400, 600, 800, 1000], seeds: [0], default_seeds: [0, 1, 2, 3, 4]}
    quick: {slots: [40, 80], seeds: [0], default_seeds: [0, 1, 2]}
  fig9_start:                   # agents trained from scenario.start_xyz_m, evaluated from each start
    schemes: [aisle, upper_bound, fsd, tdq, tdq_ddpg, tps, random, planned, circle, hover]
    paper: {starts: [[0, 0, 100], [0, 500, 100], [500, 0, 100], [500, 500, 100]], seeds: [0], default_seeds: [0, 1, 2, 3, 4]}
    quick: {starts: [[0, 0, 100], [500, 500, 100]], seeds: [0], default_seeds: [0, 1, 2]}
  trajectories:                 # the default point: every scheme's path
    schemes: [aisle, upper_bound, fsd, tdq, tdq_ddpg, tps, random, hover, circle, planned]
    paper: {seeds: [0]}
    quick: {seeds: [0]}
  qos:                          # what a per-user rate floor costs
    schemes: [aisle, upper_bound]
    paper: {min_rate_bps_hz: [0.0, 0.0025, 0.005, 0.01, 0.02], seeds: [0]}
    quick: {min_rate_bps_hz: [0.0, 0.01], seeds: [0]}
  layouts:                      # the default point for other draws of the users (scenario.users_seed; 7 the default)
    schemes: [aisle, upper_bound, fsd, tdq, tdq_ddpg, tps, random, planned, circle, hover]
    paper: {users_seeds: [7, 1, 2, 3, 4, 5, 6, 8, 9, 10], seeds: [0]}
    quick: {users_seeds: [7, 1, 2], seeds: [0]}
  settling:                     # the default point's trained schemes trained on until their greedy evaluations settle
    schemes: [aisle, fsd, tdq, tdq_ddpg, tps]   # (learning.settle_tol; window 5 or learning.settle_window), or to the cap
    paper: {max_episodes: [1000], seeds: [0]}
    quick: {max_episodes: [30], seeds: [0]}
  calibration:                  # the upper bound's claims over beta x sigma^2 x Z_min (not per reading: it sets beta)
    schemes: [upper_bound]      # in every cell: at each element count (first power), at each power (default elements)
    trap: planned               # against the upper bound over beta x trap_elements (default sigma^2 and Z_min)
    paper:
      beta: [1.0e-5, 3.162e-5, 1.0e-4, 3.162e-4, 1.0e-3]
      noise_dbm: [-80.0, -90.0]
      z_min_m: [50.0, 100.0]
      elements: [50, 100, 150, 200, 250]
      p_max_dbm: [20.0, 30.0]
      trap_elements: [50, 100, 150, 200, 250]
      seeds: [0]
    quick:
      beta: [1.0e-5, 1.0e-4, 1.0e-3]
      noise_dbm: [-80.0, -90.0]
      z_min_m: [50.0]
      elements: [50, 100, 250]
      p_max_dbm: [20.0, 30.0]
      trap_elements: [50, 100, 250]
      seeds: [0]

  scale:                        # beyond the paper (issue 27; aisle/experiments/scale.py): N users x S IRSs (the documented
    schemes: [aisle, upper_bound, planned, fsd, random]   # sites of S; traversal.search auto, learning.heads auto), each
    paper:                      #   size over users_seeds layouts; a run store of its own (results/<profile>/scale/)
      sizes: [[3, 2], [3, 3], [3, 4], [4, 2], [4, 3], [4, 4], [6, 2], [6, 3], [6, 4], [8, 2], [8, 3], [8, 4]]
      users_seeds: [1, 2, 3]
      seeds: [0]
    quick:
      sizes: [[3, 2], [8, 4]]
      users_seeds: [1]
      seeds: [0]

  tuning:                       # the tuning search (issue 25; aisle/experiments/tuning.py): `make tune`, tuning/dvc.yaml,
    reading: free-space         #   never part of `dvc repro`; every configuration at learning.episodes on the tuning
    search:                     #   layouts, scored by the greedy evaluation; the rule (fixed before the search ran): the
      aisle:                    #   highest mean total EE wins, within 1 % is a tie, a tie goes to the one listed first
        default: {}
        lr-3e-4: {iq.lr: 3.0e-4}
        lr-3e-5: {iq.lr: 3.0e-5}
        target-4: {iq.target: true, iq.target_update: 4}
        target-100: {iq.target: true, iq.target_update: 100}
        temperature-0.1: {iq.temperature: 0.1}
        temperature-0.001: {iq.temperature: 0.001}
        wide: {hidden: [128, 128]}
        gamma-0.9: {gamma: 0.9}            # round 2 (docs/model.md, tuning): the round-1 winner, a shorter horizon
        gamma-0.95: {gamma: 0.95}
      fsd:
        default: {}
        lr-3e-4: {iq.lr: 3.0e-4}
        lr-3e-5: {iq.lr: 3.0e-5}
        target-4: {iq.target: true, iq.target_update: 4}
        target-100: {iq.target: true, iq.target_update: 100}
        temperature-0.1: {iq.temperature: 0.1}
        temperature-0.001: {iq.temperature: 0.001}
        wide: {hidden: [128, 128]}
        gamma-0.9: {gamma: 0.9}
        gamma-0.95: {gamma: 0.95}
      tdq:
        default: {}
        n10: {dqn.n_step: 10}
        n10-lr-3e-4: {dqn.n_step: 10, dqn.lr: 3.0e-4}
        n10-target-100: {dqn.n_step: 10, dqn.target_update: 100}
        n10-eps-0.2: {dqn.n_step: 10, dqn.eps_fraction: 0.2}
        n10-wide: {dqn.n_step: 10, hidden: [128, 128]}
        n5-mse: {dqn.n_step: 5, dqn.loss: mse}
        n20: {dqn.n_step: 20}
        n20-gamma-0.9: {dqn.n_step: 20, gamma: 0.9}
        n20-gamma-0.95: {dqn.n_step: 20, gamma: 0.95}
      tdq_ddpg:
        default: {}
        lr-1e-4: {ddpg.lr_actor: 1.0e-4, ddpg.lr_critic: 1.0e-4}
        critic-1e-3: {ddpg.lr_actor: 1.0e-4, ddpg.lr_critic: 1.0e-3}
        tau-0.02: {ddpg.tau: 0.02}
        noise-0.2: {ddpg.noise_std: 0.2}
        noise-0.05: {ddpg.noise_std: 0.05}
        every-update: {ddpg.policy_frequency: 1}
        wide: {ddpg.hidden: [128, 128]}
        wide-gamma-0.9: {ddpg.hidden: [128, 128], gamma: 0.9}
        wide-gamma-0.95: {ddpg.hidden: [128, 128], gamma: 0.95}
      tps:
        default: {}
        n10: {dqn.n_step: 10}
        n10-lr-3e-4: {dqn.n_step: 10, dqn.lr: 3.0e-4}
        n10-target-100: {dqn.n_step: 10, dqn.target_update: 100}
        n10-eps-0.2: {dqn.n_step: 10, dqn.eps_fraction: 0.2}
        n10-wide: {dqn.n_step: 10, hidden: [128, 128]}
        n5-mse: {dqn.n_step: 5, dqn.loss: mse}
        n20: {dqn.n_step: 20}
        n20-gamma-0.9: {dqn.n_step: 20, gamma: 0.9}
        n20-gamma-0.95: {dqn.n_step: 20, gamma: 0.95}
    paper: {users_seeds: [11, 12], seeds: [0, 1], configs: null}   # 5 schemes x 10 configurations x 2 layouts x 2 seeds
    quick: {users_seeds: [11], seeds: [0], configs: 2}             # the tests' tiny search

notebooks:
  scenario:
    grid_n: 41                  # heat-map grid points per axis
    altitude_m: 100.0           # heat-map altitude
  slot_solvers:
    seed: 0
    n_p2_states: 40             # random states, P2 vs dense search
    n_p3_states: 200            # random gain vectors, P3 SCA vs exact
  fading:                       # Fig. 5's designs under Rician NLoS draws (notebooks/fading.py)
    draws: 200                  # channel draws per designed episode
    seed: 0                     # with each point's evaluation key, seeds its draws
