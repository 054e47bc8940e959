# SPDX-License-Identifier: AGPL-3.0-or-later
# Snakemake 7 (built-in Slurm executor) profile for a cohort on a cluster:
#   snakemake --snakefile workflow/Snakefile --profile workflow/profiles/slurm \
#             --config cases=CASES_DIR results=RESULTS_DIR
# Start it on a login node inside tmux/screen: the Snakemake process submits one sbatch job per step of
# a case (validate, collect and plot run on the login node) and waits for them. medialabc must be on
# PATH on the compute nodes too (e.g. a shared install; add `module load ...` to your shell setup).
# Set your site's account and partition (or drop them to use the defaults) before the first call.
slurm: true
jobs: 100                      # sbatch jobs queued or running at once
keep-going: true               # a job Slurm kills (time, memory) does not stop the other cases
rerun-incomplete: true
latency-wait: 60               # shared filesystems show a job's outputs late
max-jobs-per-second: 5
max-status-checks-per-second: 1
printshellcmds: true
default-resources:
  - slurm_account="default"
  - slurm_partition="default"
  - mem_mb=1024               # the run/query/report rules set their own from the input size
  - runtime=30                 # minutes
  - cpus_per_task=1
  - tasks=1
  - nodes=1
set-threads:
  - run=1                      # one core per case: cases, not threads, are the parallelism
