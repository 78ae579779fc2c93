# Continuation of periodic orbits (config `continuation`, cvbvs.pipeline.orbits): one job per
# entry writes a NetCDF per branch and the table of its bifurcation points; its figure
# overlays the brute-force sweep the entry names.
from cvbvs.pipeline.orbits import load_continuations, sweep_rows

# checked by check_config in common.smk already (the one gate): no error here
ORBITS = {c.name: c for c in load_continuations(config, STUDIES)}
# The core of the continuation, and the module of its job and files: an edit reruns every
# continuation (and no simulation); CORE_FINGERPRINT stands for the model and the integrator.
ORBIT_SOURCES = sorted(str(p) for p in (PACKAGE / "continuation").glob("*.py")) + [
    str(PACKAGE / "pipeline" / f) for f in ("orbits.py", "dataset.py")]


def orbit_sweep_inputs(name):
    return [paths.analysed_file(s, paths.format_number(w))
            for s, w in sweep_rows(ORBITS[name], STUDIES)]


def all_orbits():
    return [paths.orbits_dir(name) for name in ORBITS]


def all_orbit_figures():
    return [paths.orbits_figure_stem(name) + ".png" for name in ORBITS]


rule continue_orbits:
    priority: PRIORITY["batches"]
    input:
        core=CORE_FINGERPRINT,
        kernel=KERNEL,
        code=ORBIT_SOURCES,
        profile=lambda w: profile_file(ORBITS[w.name].job),
        # a `seeds: sweep` entry's brute-force diagram (its job names the file)
        seeds=lambda w: [ORBITS[w.name].job.seeds] if ORBITS[w.name].job.seeds else [],
    output:
        directory(paths.orbits_dir("{name}")),
    params:
        job=lambda w: ORBITS[w.name].job.to_json(),
    log:
        paths.log_file("orbits", "{name}"),
    wildcard_constraints:
        name=paths.STUDY_NAME,
    run:
        run_command("cvbvs.cli", ["continue", "--name", wildcards.name, "--job", params.job,
                                  "-o", output[0]], log[0], kernel=input.kernel)


rule orbits_figure:
    priority: PRIORITY["results"]
    input:
        orbits=paths.orbits_dir("{name}"),
        sweeps=lambda w: orbit_sweep_inputs(w.name),
        code=PLOT_SOURCES,
    output:
        png=paths.orbits_figure_stem("{name}") + ".png",
        svg=paths.orbits_figure_stem("{name}") + ".svg",
    log:
        paths.log_file("figures", "orbits", "{name}"),
    wildcard_constraints:
        name=paths.STUDY_NAME,
    run:
        run_command("cvbvs.plots.__main__", ["figure", "orbits", output.png[:-4],
                                             input.orbits, input.sweeps], log[0])
