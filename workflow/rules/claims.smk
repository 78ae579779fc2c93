# Stage 4b: the paper's claims judged on the analysed datasets, one verdict per claim, in
# results/claims.json; the book reads the verdicts from there.  `python -m cvbvs.paper.claims`
# does the work (cvbvs/paper/claims/studies.py says which studies the claims are judged on).


def claims_inputs(keep=lambda name: True):
    """The analysed datasets of every sweep (not example points, maps or continuations) whose
    name ``keep`` accepts, in the config's order of studies and omegas: the order the
    verdicts are computed in."""
    return [paths.analysed_file(name, paths.format_number(w)) for name, s in STUDIES.items()
            if keep(name) and not (s.map or s.continuation or is_example(name))
            for w in s.omegas]


rule claims:
    conda:
        ENV
    input:
        analysed=claims_inputs(),
        orbits=all_orbits(),  # the jump claims again on located folds (continuation.smk)
        code=PAPER_SOURCES,
    output:
        paths.CLAIMS,
    log:
        paths.log_file("claims"),
    shell:
        "python -m cvbvs.paper.claims --out {output:q} {input.analysed:q} "
        "--orbits {input.orbits:q} > {log} 2>&1"
