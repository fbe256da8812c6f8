# The Hydra settings every entry point shares: run in the working directory (outputs go where
# `out=` says), no .hydra/ folder, logs to stdout; multirun sweeps under multirun/<config name>/.
defaults:
  - override job_logging: stdout
run:
  dir: .
sweep:
  dir: multirun/${hydra.job.config_name}
output_subdir: null
job:
  chdir: false
