"""Bad input is rejected before any job runs, with a message naming the field and what it
may be.

Each case edits the tiny config (.test/config) of a fresh project copy, or writes a bad
profile YAML that a study points to, and dry-runs Snakemake (``snakemake -n``): it must exit
non-zero, create nothing under results/, and say on stderr which field is wrong and what is
allowed there.
"""

from pathlib import Path

import pytest
import yaml

from tiny_project import copy_project, run_snakemake

BAD_PROFILE = "config/user-profile.yaml"  # relative to the project: Snakemake's working dir


def _study(name, **changes):
    def change(c):
        c["studies"][name].update(changes)
    return change


def _fixed(name, **changes):
    def change(c):
        c["studies"][name].setdefault("fixed", {}).update(changes)
    return change


def _settings(**changes):
    def change(c):
        c["settings"].update(changes)
    return change


def _top(**changes):
    def change(c):
        c.update(changes)
    return change


def _profile(section, **changes):
    """A user profile (the literal one with ``changes`` in ``section``) used by study kbN."""
    def write(work: Path):
        from cvbvs.model.profile import load_profile

        data = load_profile("literal").to_dict()
        data[section].update(changes)
        (work / BAD_PROFILE).write_text(yaml.safe_dump(data))

    return write


# id -> (config change, profile writer or None, the field named, the allowed values stated)
CASES = {
    "unknown-top-level-key": (_top(colour="red"), None,
                              "colour: unknown top-level key",
                              "allowed: ['kernel', 'workers', 'job_selection', 'only', "
                              "'settings', 'studies', 'basins', 'continuation']"),
    "unknown-study-key": (_study("kbN", colour="red"), None,
                          "studies.kbN.colour: unknown key",
                          "allowed: ['batch', 'continuation', 'description', "),
    "unknown-settings-key": (_settings(speed=1), None, "settings.speed: unknown run setting",
                             "allowed: ['transient_periods', "),
    "unknown-study-in-only": (_top(only=["kbN", "kbM"]), None, "only[1]: unknown study 'kbM'",
                              "one of ['kbN', 'fp', 'dx', 'convergence']"),
    "unknown-profile-name": (_study("kbN", profile="no-such-profile"), None,
                             "studies.kbN.profile",
                             "one of ['diagnostic', 'light-beam', 'literal']"),
    "missing-profile-file": (_study("kbN", profile="config/missing.yaml"), None,
                             "studies.kbN.profile: profile 'config/missing.yaml': no such file",
                             "one of ['diagnostic', 'light-beam', 'literal']"),
    "unknown-parameter": (_study("kbN", parameter="speed"), None, "studies.kbN.parameter",
                          "must be one of ['kbN', 'kbL', 'mu', "),
    "unknown-kernel": (_top(kernel="gpu"), None, "kernel", "must be one of ['aot', 'jit']"),
    "unknown-workers": (_top(workers="threads"), None, "workers", "must be one of ['warm', 'process']"),
    "unknown-job-selection": (_top(job_selection="ilp"), None, "job_selection",
                              "must be one of ['priority', 'snakemake']"),
    "unknown-method": (_settings(method="euler"), None, "settings.method",
                       "must be one of ['etdrk4', 'rk4']"),
    "unknown-option": (_study("kbN", options={"colour": "red"}), None,
                       "studies.kbN.options.colour: unknown option", "allowed: ['cubic_projection'"),
    "unknown-option-value": (_study("kbN", options={"gravity": "up"}), None,
                             "studies.kbN.options.gravity", "must be one of ['paper', 'full', 'off']"),
    "string-for-omega": (_study("kbN", omegas=[1.95, "fast"]), None, "studies.kbN.omegas[1]",
                         "expected a number > 0, got 'fast'"),
    "string-for-fixed-mu": (_fixed("kbN", mu="heavy"), None, "studies.kbN.fixed.mu",
                            "expected a number > 0, got 'heavy'"),
    "string-for-setting": (_settings(sampled_periods="many"), None,
                           "settings.sampled_periods",
                           "expected an integer >= 1, got 'many'"),
    "lyapunov-rtol-negative": (_settings(lyapunov_rtol=-0.1), None,
                               "settings.lyapunov_rtol", "expected a number >= 0"),
    "lyapunov-budget-below-sampled": (_settings(lyapunov_max_periods=10), None,
                                      "settings.lyapunov_max_periods",
                                      "must be an integer >= sampled_periods="),
    "unknown-stop-mode": (_settings(stop="sometimes"), None, "settings.stop",
                          "must be one of ['fixed', 'settled']"),
    "settle-rtol-one": (_settings(settle_rtol=1.0), None, "settings.settle_rtol",
                        "expected a number"),
    "omega-zero": (_study("kbN", omegas=[0]), None, "studies.kbN.omegas[0]",
                   "expected a number > 0, got 0"),
    "fixed-mass-ratio-zero": (_fixed("kbN", mu=0.0), None, "studies.kbN.fixed.mu",
                              "expected a number > 0, got 0.0"),
    "fixed-n-modes-zero": (_fixed("kbN", n_modes=0), None, "studies.kbN.fixed.n_modes",
                           "expected an integer in [1, 32], got 0"),
    "fixed-n-modes-above-the-limit": (_fixed("kbN", n_modes=100), None,
                                      "studies.kbN.fixed.n_modes",
                                      "expected an integer in [1, 32], got 100"),
    "geometry-over-determined": (_fixed("dx", b=0.3), None,
                                 "studies.dx.fixed.b and studies.dx.grid: dx and b "
                                 "over-determine the geometry", "give one of them"),
    "study-name-is-a-path": (lambda c: c["studies"].update({"../x": c["studies"].pop("fp")}),
                             None, "studies.'../x': not a valid study name",
                             "a letter or digit, then letters, digits"),
    "fixed-b-outside-unit": (_fixed("kbN", b=1.5), None, "studies.kbN.fixed.b",
                             "expected a number in [0, 1], got 1.5"),
    "fixed-x0-negative": (_fixed("kbN", x0=-0.1), None, "studies.kbN.fixed.x0",
                          "expected a number in [0, 1], got -0.1"),
    "grid-moves-b-outside-unit": (lambda c: c["studies"]["dx"]["grid"].update(first=-200),
                                  None, "studies.dx.grid: b", "must lie in [0, 1]"),
    "grid-empty": (_study("convergence", grid={"values": []}), None,
                   "studies.convergence.grid.values",
                   "expected a non-empty list of numbers"),
    "grid-not-increasing": (_study("convergence", grid={"values": [3, 1, 2]}), None,
                            "studies.convergence.grid.values", "must be strictly increasing"),
    "grid-last-before-first": (lambda c: c["studies"]["kbN"]["grid"].update(last=1), None,
                               "studies.kbN.grid.last", "must be >= first (2)"),
    "grid-negative-step": (lambda c: c["studies"]["kbN"]["grid"].update(step=-1.0), None,
                           "studies.kbN.grid.step", "expected a number > 0"),
    "steps-unstable-for-rk4": (_settings(method="rk4"), None,
                               "studies.kbN.settings.steps_per_period: at omega=1.95",
                               "128 steps per period is unstable for rk4"),
    "steps-below-accuracy-floor": (_settings(steps_per_period=8, dense_per_period=8), None,
                                   "settings.steps_per_period",
                                   "expected an integer >= 16"),
    "dense-not-dividing-steps": (_settings(steps_per_period=100), None,
                                 "studies.kbN.settings.dense_per_period",
                                 "must divide steps_per_period=100"),
    "starts-random-negative": (_study("kbN", starts={"random": -1}), None,
                               "studies.kbN.starts.random", "expected an integer in [0, 64]"),
    "starts-unknown-key": (_study("kbN", starts={"colour": 1}), None,
                           "studies.kbN.starts.colour: unknown key",
                           "allowed: ['random', 'seed', 'continuation', 'robustness']"),
    "basin-unknown-study": (_top(basins=[{"study": "kbM", "value": 1e11}]), None,
                            "basins[0].study: unknown study 'kbM'",
                            "one of ['convergence', 'dx', 'fp', 'kbN']"),
    "basin-study-without-starts": (_top(basins=[{"study": "kbN", "value": 1e11}]), None,
                                   "basins[0].study: study 'kbN' has no `starts`",
                                   "its several starts"),
    "basin-bad-axis": (lambda c: (c["studies"]["kbN"].update(starts={}),
                                  c.update(basins=[{"study": "kbN", "value": 1e11,
                                                    "axes": ["y2", "vz"]}])), None,
                       "basins[0].axes[1]: must be a dof (y1, y2, yb1 ..)",
                       "or its velocity (dy1, dy2, dyb1 ..), got 'vz'"),
    "basin-grid-too-small": (_top(basins=[{"study": "kbN", "value": 1e11, "grid": 1}]), None,
                             "basins[0].grid", "expected an integer in [2, 200], got 1"),
    "profile-unknown-key": (_study("kbN", profile=BAD_PROFILE), _profile("vehicle", m3=1.0),
                            "studies.kbN.profile: profile 'config/user-profile.yaml': "
                            "profile.vehicle.m3: unknown key", "allowed: ['cs1', "),
    "profile-mass-zero": (_study("kbN", profile=BAD_PROFILE), _profile("vehicle", m1=0.0),
                          "profile.vehicle.m1", "must be > 0, got 0.0"),
    "profile-stiffness-negative": (_study("kbN", profile=BAD_PROFILE),
                                   _profile("vehicle", kt1=-1.0e9),
                                   "profile.vehicle.kt1", "must be > 0"),
    "profile-cubic-stiffness-negative": (_study("kbN", profile=BAD_PROFILE),
                                         _profile("beam", kb2=-1.0),
                                         "profile.beam.kb2", "must be >= 0"),
    "profile-string-for-number": (_study("kbN", profile=BAD_PROFILE), _profile("beam", L="long"),
                                  "profile.beam.L", "expected a number, got 'long'"),
    "profile-n-modes-zero": (_study("kbN", profile=BAD_PROFILE),
                             _profile("geometry", n_modes=0),
                             "profile.geometry.n_modes", "must be >= 1, got 0"),
    "profile-position-outside-unit": (_study("kbN", profile=BAD_PROFILE),
                                      _profile("geometry", x0=1.2),
                                      "profile.geometry.x0", "must lie in [0, 1], got 1.2"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_input_is_rejected_before_any_job(tmp_path, case):
    change, write_profile, field, allowed = CASES[case]
    work = copy_project(tmp_path, items=("Snakefile", "workflow", "cvbvs"), kernel=False)
    path = work / "config" / "config.yaml"
    config = yaml.safe_load(path.read_text())
    change(config)
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    if write_profile is not None:
        write_profile(work)
    proc = run_snakemake(work, "-n", "-j1", check=False)
    assert proc.returncode != 0, proc.stdout
    message = proc.stderr
    assert "cvbvs: invalid configuration: " in message, message
    assert field in message, message
    assert allowed in message, message
    assert not (work / "results").exists() or not any((work / "results").rglob("*"))


def test_the_shipped_configs_load():
    from cvbvs.pipeline.studies import load_studies

    root = Path(__file__).resolve().parents[1]
    for path in ("config/config.yaml", ".test/config/config.yaml"):
        assert load_studies(yaml.safe_load((root / path).read_text()))


def test_only_restricts_the_run_to_the_named_studies():
    from cvbvs.pipeline.studies import load_studies

    root = Path(__file__).resolve().parents[1]
    config = yaml.safe_load((root / ".test/config/config.yaml").read_text())
    assert list(load_studies({**config, "only": ["fp", "kbN"]})) == ["kbN", "fp"]
