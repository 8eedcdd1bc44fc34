# repro: the top-level config. A paper (conf/paper/<key>.yaml) selects the model, controller, integrator
# and trajectory it uses and lists its experiments and figures; each experiment re-composes this config
# with its own overrides, and the command line's overrides are applied on top of every experiment.
defaults:
  - root_schema
  - paper: veldpaus1996
  - _self_

experiment: null      # run one experiment (and the figures that use it); null = all of the paper's
results_dir: results  # results/<paper key>/ is written here (in a multirun: inside each job's folder)
cache: true           # reuse Results whose configuration, code and dependency versions are unchanged
cache_dir: .repro-cache   # the content-addressed cache (share it between jobs of a sweep)
sensitivity: false    # also rerun every claim under each declared alternative reading (SENSITIVITY.md)
jobs: 0               # experiments run in parallel processes (0: one per core, 1: in this process)
max_samples: 2000000  # refuse an experiment of more samples (sim.duration / integrator.dt) before any work

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
  callbacks:
    gather:
      _target_: repro.sweep.GatherSweep
