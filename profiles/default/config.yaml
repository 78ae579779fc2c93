# Snakemake loads this profile for every run of this workflow (workflow/profiles/default).
# The greedy scheduler: the default ILP scheduler re-solves an integer program over all
# ready jobs each round, which with ~2 000 cheap per-value jobs costs the main process more
# CPU than the jobs' own start-up (measured: ~0.2 s per job on this machine).
scheduler: greedy
# After a crash (SIGKILL, power loss) the jobs that were running are marked incomplete: rerun
# them instead of refusing to start.  Their outputs are written atomically (temporary file,
# then rename), so no partial file ever sits under a final name; see README "Running".
rerun-incomplete: true
# No block per job (the rule, its wildcards and its 1-27 kB parameters): with ~3 000 jobs
# the dry run printed 31 785 lines.  What is left is the job count per rule and the
# "N of M steps done" progress; a batch job's log counts its values ([k/n] key: status).
quiet: [rules]
# Run `run:` jobs in threads of the main process, where they hand their command to warm worker
# processes (cvbvs/pipeline/workers.py): without it each per-value job would start a process
# of its own (~0.3 s of CPU against ~0.03 s of work, README "Where the time goes").
force-use-threads: true
# Rank ready jobs by priority only: by default the greedy scheduler also sums the sizes of
# every ready job's input files each round (no temp files here, so it ranks nothing), which
# with ~2 000 ready per-value jobs was a fifth of the main process's CPU (cProfile).
scheduler-greedy-omit-prioritize-by-temp-and-input: true
