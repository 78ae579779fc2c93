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
    conda:
        ENV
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
    shell:
        "CVBVS_AOT_DIR=$(dirname {input.kernel:q}) python -m cvbvs continue "
        "--name {wildcards.name:q} --job {params.job:q} -o {output:q} 2> {log:q}"


rule orbits_figure:
    priority: PRIORITY["results"]
    conda:
        ENV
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
    shell:
        "python -m cvbvs.plots figure orbits $(dirname {output.png:q})/{wildcards.name} "
        "{input.orbits:q} {input.sweeps:q} > {log:q} 2>&1"
