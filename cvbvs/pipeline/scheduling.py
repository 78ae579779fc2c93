"""Snakemake's choice of the next jobs, at a cost that does not grow with the ready jobs.

Snakemake runs a scheduling round each time a job ends.  With the greedy scheduler (our
profile's), a round's job selection walks every ready job several times in Python: it
computes each job's resource vector and reward, the remaining jobs of the whole DAG and the
sizes of every ready job's inputs (which our profile tells it to ignore), and then the
greedy knapsack passes.  With the default config about 2 600 jobs are ready at once, and a
settled per-value job takes ~40 ms: while the paper's values ran, the main process kept the
two job slots busy only 0.9-1.6 of 2 (1.7-2.0 with this; the paper's book after 2.5 min of
the whole run instead of 4.4).  On the paper's config alone (~1 700 jobs) the main process's
CPU halves, 47.7 -> 25.8 s, and every file is the same (``benchmarks/pipeline.py
--selection``; README, "Where the time goes").

:func:`select_by_priority` picks exactly what the greedy scheduler picks when rewards are
priorities (``scheduler-greedy-omit-prioritize-by-temp-and-input``) and greediness is 1:
again and again, the ready job of highest priority that fits the free resources, ties in the
order the ready jobs are given (tests/test_scheduling.py checks it against Snakemake's own
greedy selection).  It sorts once and stops when no core is left.  :func:`install` puts it
in place of the scheduler's job selector, for a local run with that scheduler only; any
other run keeps Snakemake's.
"""

from __future__ import annotations

from operator import attrgetter
from typing import Iterable, Mapping


def select_by_priority(jobs: Iterable, free: Mapping[str, int]) -> list:
    """The jobs the greedy scheduler selects from ``jobs`` (each with ``priority`` and
    ``scheduler_resources``) within the ``free`` resources: by priority, highest first,
    each one that fits."""
    free = dict(free)
    chosen = []
    for job in sorted(jobs, key=attrgetter("priority"), reverse=True):  # stable: ties keep order
        need = job.scheduler_resources
        wants = {name: need.get(name, 0) for name in free}
        if all(n <= free[name] for name, n in wants.items() if n > 0):
            chosen.append(job)
            for name, n in wants.items():
                free[name] -= n
            if free.get("_cores", 1) <= 0:
                break
    return chosen


def applies(workflow) -> bool:
    """Whether this run's job selection is the greedy one :func:`select_by_priority` equals:
    local, greedy with greediness 1 and rewards by priority alone, no job-rate limit, and
    the scheduler has what :func:`install`'s selector uses (Snakemake 9.27's internals)."""
    scheduler = getattr(workflow, "scheduler", None)
    selector = getattr(scheduler, "_scheduler", None)
    settings = getattr(selector, "settings", None)
    return bool(workflow.local_exec and scheduler is not None
                and getattr(scheduler, "job_rate_limiter", None) is None
                and all(hasattr(scheduler, name) for name in
                        ("_lock", "resources", "validate_job", "update_available_resources"))
                and type(selector).__module__ == "snakemake.scheduling.greedy"
                and getattr(settings, "greediness", None) == 1
                and getattr(settings, "omit_prioritize_by_temp_and_input", False))


def install(workflow) -> bool:
    """Use :func:`select_by_priority` as ``workflow.scheduler``'s job selector where it
    :func:`applies`; returns whether it does.  What Snakemake's selector does besides
    choosing is kept: each job's resources are validated once, and the chosen jobs' resources
    are taken from the free ones under the scheduler's lock."""
    if not applies(workflow):
        return False
    scheduler = workflow.scheduler

    def job_selector(jobs):
        for job in jobs:
            scheduler.validate_job(job)
        with scheduler._lock:
            if scheduler.resources["_cores"] == 0:
                return []
            chosen = select_by_priority(jobs, scheduler.resources)
            scheduler.update_available_resources(chosen)
        return chosen

    scheduler.job_selector = job_selector
    return True
