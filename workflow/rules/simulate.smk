# Stage 1: one job per parameter value.


rule compile_kernel:
    """Compile the numba kernels ahead of time, once, so that per-value jobs skip numba."""
    conda:
        ENV
    input:
        sources=[str(PACKAGE / "solve" / "kernels.py"), str(PACKAGE / "solve" / "aot.py")],
    output:
        KERNEL,
    log:
        "logs/compile_kernel.log",
    params:
        mode=config.get("kernel", "aot"),
    shell:
        """
        if [ {params.mode} = aot ]; then
            python -m cvbvs.solve.aot $(dirname {output:q}) > {log:q} 2>&1
        else
            python -c 'from cvbvs.solve.kernels import integrate_steps' > {log:q} 2>&1 && touch {output:q}
        fi
        """


rule core_fingerprint:
    """Content hashes of the science code a simulation depends on (see CORE_FINGERPRINT)."""
    conda:
        ENV
    input:
        CORE_SOURCES,
    output:
        CORE_FINGERPRINT,
    log:
        "logs/core_fingerprint.log",
    shell:
        # hash the content; keep the paths relative to the package (a moved checkout
        # is the same code)
        "(sha256sum {input:q} | sed 's| .*/cvbvs/| cvbvs/|') > {output:q} 2> {log:q}"


rule simulate_batch:
    """Several points in one process (a study's ``batch``, or a continuation chain): one
    .npz per point in the batch's directory."""
    priority: PRIORITY["batches"]
    input:
        core=CORE_FINGERPRINT,
        kernel=KERNEL,
        profile=lambda w: profile_file(batch_of(w)[0]),
        starts=lambda w: multistart_sources(batch_of(w)[0]),
    output:
        directory(paths.batch_dir("{study}", "{omega}", "{batch}")),
    params:
        job=lambda w: batch_job(batch_of(w)).to_json(),
    log:
        "logs/batches/{study}/omega{omega}/{batch}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
        omega="[^/]+",
        batch="b[0-9]+",
    run:
        run_command("cvbvs.cli", ["batch", "--job", params.job, "-o", output[0]], log[0],
                    kernel=input.kernel)


rule simulate_value:
    """One point: writes Poincare samples, the dense record and the status to a light .npz."""
    priority: priority_of("values")
    input:
        core=CORE_FINGERPRINT,
        kernel=KERNEL,
        profile=lambda w: profile_file(point_of(w)),
        starts=lambda w: multistart_sources(point_of(w)),
    output:
        paths.sim_file("{study}", "{omega}", "{key}"),
    params:
        job=lambda w: point_of(w).job().to_json(),
    log:
        "logs/sims/{study}/omega{omega}/{key}.log",
    wildcard_constraints:
        study=paths.STUDY_NAME,
        omega="[^/]+",
        key="[^/]+",
    run:
        run_command("cvbvs.cli", ["point", "--job", params.job, "-q", "-o", output[0]], log[0],
                    kernel=input.kernel)
