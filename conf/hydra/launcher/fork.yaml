# @package hydra.launcher
# repro's local parallel launcher: the jobs in worker processes forked from the sweep's own (Linux):
#   repro -m hydra/launcher=fork experiment=fig5 model.k=0.2,0.46,1,5
# Like hydra/launcher=joblib, without its workers' fresh start (hydra_plugins/repro_launcher).
_target_: hydra_plugins.repro_launcher.fork_launcher.ForkLauncher
n_jobs: 0  # worker processes; 0: one per core
