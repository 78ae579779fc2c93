"""The jobs of the pipeline, typed: a :class:`PointJob` (one parameter point) and a
:class:`BatchJob` (several points of one study and omega in one process).

A job's JSON (:meth:`to_json`, canonical: sorted keys) is everything that determines its
results: the workflow passes it to ``cvbvs point --job`` / ``cvbvs batch --job`` and uses it
as the rule's parameters, so a change of any of it -- and nothing else -- reruns the job.
The command line reads it back with :meth:`from_json` and runs it; there is no other route
from the config to the kernel.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Iterator


class JobError(ValueError):
    """A job's JSON (``--job``) is malformed; the message says where and what was expected."""


def _parse(text: str, required: tuple[str, ...]) -> dict:
    try:
        job = json.loads(text)
    except json.JSONDecodeError as err:
        raise JobError(f"--job: not valid JSON (line {err.lineno}, column {err.colno}: "
                       f"{err.msg})") from None
    if not isinstance(job, dict):
        raise JobError(f"--job: expected a JSON object, got {type(job).__name__}")
    for key in required:
        if key not in job:
            raise JobError(f"--job.{key}: missing")
    for key in ("overrides", "settings", "options"):
        if not isinstance(job.get(key) or {}, dict):
            raise JobError(f"--job.{key}: expected a JSON object, got {job[key]!r}")
    return job


@dataclass(frozen=True)
class PointJob:
    profile: str  #: built-in profile name or YAML path
    overrides: dict = field(default_factory=dict)  #: dimensionless parameters (omega, kbN ..)
    settings: dict = field(default_factory=dict)  #: fields of RunSettings
    options: dict = field(default_factory=dict)  #: over the profile's options
    #: several starts (cvbvs.pipeline.multistart: random, seed, continuation, robustness)
    starts: dict = field(default_factory=dict)

    def to_json(self) -> str:
        return _dump({"profile": self.profile, "overrides": self.overrides,
                      "settings": self.settings}, self.options, self.starts)

    @classmethod
    def from_json(cls, text: str) -> "PointJob":
        job = _parse(text, ("profile",))
        return cls(profile=job["profile"], overrides=dict(job.get("overrides") or {}),
                   settings=dict(job.get("settings") or {}),
                   options=dict(job.get("options") or {}),
                   starts=dict(job.get("starts") or {}))

    def updated(self, overrides: dict | None = None, settings: dict | None = None) -> "PointJob":
        """This job with some overrides and settings replaced (the command line's --set)."""
        return replace(self, overrides={**self.overrides, **(overrides or {})},
                       settings={**self.settings, **(settings or {})})

    def run(self, progress: Callable[[float], None] | None = None):
        """Simulate the point; returns its :class:`~cvbvs.solve.simulate.Result`."""
        from ..solve.simulate import run_settings, simulate

        return simulate(_profile(self.profile, self.options), run_settings(self.settings),
                        progress=progress, **self.overrides)


@dataclass(frozen=True)
class BatchJob:
    profile: str
    settings: dict
    points: tuple  #: ((key, overrides), ...) in run order
    continuation: bool = False  #: each point starts from the previous point's final state
    options: dict = field(default_factory=dict)
    starts: dict = field(default_factory=dict)  #: as PointJob.starts

    @classmethod
    def from_points(cls, points) -> "BatchJob":
        """The batch of these :class:`~cvbvs.pipeline.studies.Point` (one study and omega)."""
        first = points[0]
        return cls(profile=first.profile, settings=first.settings,
                   points=tuple((p.key, p.overrides) for p in points),
                   continuation=first.continues, options=first.options,
                   starts=first.starts)

    def to_json(self) -> str:
        return _dump({"profile": self.profile, "settings": self.settings,
                      "continuation": self.continuation,
                      "points": [{"key": k, "overrides": ov} for k, ov in self.points]},
                     self.options, self.starts)

    @classmethod
    def from_json(cls, text: str) -> "BatchJob":
        job = _parse(text, ("profile", "points"))
        points = job["points"]
        if not isinstance(points, list) or not points:
            raise JobError(f"--job.points: expected a non-empty list, got {points!r}")
        for i, p in enumerate(points):
            if not isinstance(p, dict) or not isinstance(p.get("key"), str) \
                    or not isinstance(p.get("overrides"), dict):
                raise JobError(f"--job.points[{i}]: expected {{\"key\": <name>, "
                               f"\"overrides\": {{...}}}}, got {p!r}")
        return cls(profile=job["profile"], settings=dict(job.get("settings") or {}),
                   points=tuple((p["key"], p["overrides"]) for p in points),
                   continuation=bool(job.get("continuation", False)),
                   options=dict(job.get("options") or {}),
                   starts=dict(job.get("starts") or {}))

    def point_job(self, overrides: dict) -> PointJob:
        """The job one of its points would be on its own (the provenance of its file)."""
        return PointJob(self.profile, overrides, self.settings, self.options, self.starts)

    def run(self) -> Iterator[tuple[str, PointJob, Any]]:
        """(key, the point's own job, its Result) for each point, in run order."""
        from ..solve.simulate import run_settings
        from ..solve.sweep import sweep

        results = sweep(_profile(self.profile, self.options), [ov for _, ov in self.points],
                        run_settings(self.settings), continuation=self.continuation)
        for (key, overrides), result in zip(self.points, results):
            yield key, self.point_job(overrides), result


def _profile(name: str, options: dict):
    from ..model.profile import load_profile

    profile = load_profile(name)
    return profile.replace(options=options) if options else profile


def _dump(job: dict, options: dict, starts: dict) -> str:
    """A job's canonical JSON (sorted keys).  ``options`` and ``starts`` appear only when
    set, so the JSON of every other job -- a rule's parameters, and with them what reruns --
    stays as it was before they existed."""
    extra = {k: v for k, v in (("options", options), ("starts", starts)) if v}
    return json.dumps({**job, **extra}, sort_keys=True)
