"""cvbvs.pipeline.scheduling: the job selection that replaces Snakemake's per round picks what
Snakemake's own greedy scheduler picks (rewards by priority, greediness 1), on random sets of
ready jobs -- the reference is Snakemake's code, not ours."""

import logging
import random
import sys
from dataclasses import dataclass, field

import pytest

from cvbvs.pipeline.scheduling import select_by_priority

greedy = pytest.importorskip("snakemake.scheduling.greedy")


@dataclass(eq=False)  # hashed by identity, as Snakemake's jobs are in its sets
class FakeJob:
    priority: int
    scheduler_resources: dict = field(default_factory=dict)


def snakemakes_choice(jobs, free):
    scheduler = greedy.Scheduler(
        None, greedy.SchedulerSettings(greediness=1.0, omit_prioritize_by_temp_and_input=True),
        logging.getLogger("test"))
    return scheduler.select_jobs(jobs, jobs, dict(free), {})


@pytest.mark.parametrize("seed", range(200))
def test_the_choice_equals_snakemakes_greedy_one(seed):
    rng = random.Random(seed)
    jobs = [FakeJob(rng.choice([0, 20, 25, 30, 40]),
                    {"_cores": rng.choice([1, 1, 1, 2]), "_nodes": 1, "_job_count": 1,
                     **({"mem_mb": rng.choice([100, 4000])} if rng.random() < 0.3 else {})})
            for _ in range(rng.randint(1, 60))]
    ready = set(jobs)  # Snakemake hands the ready jobs over as a set
    free = {"_cores": rng.randint(1, 4), "_nodes": sys.maxsize, "_job_count": sys.maxsize,
            **({"mem_mb": rng.choice([3000, 8000])} if rng.random() < 0.5 else {})}
    ours = select_by_priority(ready, free)
    theirs = snakemakes_choice(list(ready), free)
    assert set(ours) == set(theirs)
    assert ours, "a job of one core always fits one free core"  # (none need 0 cores)
    used = sum(j.scheduler_resources["_cores"] for j in ours)
    assert used <= free["_cores"]


def test_the_highest_priority_first_and_ties_in_the_order_given():
    a, b, c, d = FakeJob(0), FakeJob(30), FakeJob(30), FakeJob(40)
    for j in (a, b, c, d):
        j.scheduler_resources = {"_cores": 1}
    assert select_by_priority([a, b, c, d], {"_cores": 2}) == [d, b]
    assert select_by_priority([a, c, b, d], {"_cores": 3}) == [d, c, b]
    assert select_by_priority([a, b], {"_cores": 0}) == []


def test_a_job_that_does_not_fit_is_passed_over():
    big, small = FakeJob(40, {"_cores": 2}), FakeJob(0, {"_cores": 1})
    assert select_by_priority([big, small], {"_cores": 1}) == [small]
