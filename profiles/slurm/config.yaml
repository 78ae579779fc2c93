# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, in requirements.txt):
#
#     snakemake --profile profiles/slurm
#
# Set your site's partition and account below (or with --default-resources on the command
# line).  What the grouping does: a per-value job runs ~0.1-0.5 s of integration after ~0.25 s
# of start-up, far below what a scheduler should be asked to place, so
#   * per-value jobs go 50 to a SLURM job (group "values"),
#   * batch jobs (map cells, continuation chains: 10 s to a few minutes each) 8 to a SLURM job,
#   * the gathering and analysis of one study and omega run in one SLURM job (group
#     "datasets"; 20 such pairs to a submission).
# A SLURM job of a group runs its members one after another on one core; `jobs` caps the
# SLURM jobs in the queue at once.  Measured throughput and the sizing rule: book, chapter
# "Where the dynamics live".
executor: slurm
jobs: 200
latency-wait: 60
retries: 1
rerun-incomplete: true
scheduler: greedy
default-resources:
  # slurm_partition: "<your partition>"
  # slurm_account: "<your account>"
  runtime: 30          # minutes
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  book:
    runtime: 60
    mem_mb: 8000
groups:
  simulate_value: values
  simulate_batch: batches
  map_cells: batches
  gather_study: datasets
  analyse_study: datasets
group-components:
  values: 50
  batches: 8
  datasets: 20
