# cvbvs: reproduce Zhou et al. (2016) -- `snakemake -j2` runs every study of config/config.yaml.
#
# config -> per-value simulation (results/sims) -> per-study datasets (results/datasets)
#        -> analysed datasets (results/analysed) -> tables and figures (results/tables, figures)
#        -> the claims' verdicts (results/claims.json) -> the book (results/book)
# The physics lives in the cvbvs package; the rules only call it.

# The config: config/config.yaml, then any --configfile, then --config, read by
# cvbvs.pipeline.config.load_config in workflow/rules/common.smk (strictly: a duplicated key
# is an error; not by Snakemake's `configfile:`, which would drop it without a word).
include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/gather.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/maps.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/basins.smk"
include: "workflow/rules/continuation.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/book.smk"
include: "workflow/rules/paper_book.smk"


rule all:
    input:
        analysed=all_analysed(),
        tables=all_tables(),
        figures=all_figures(),
        orbits=all_orbit_figures(),
        book=all_book(),
        paper_book=paper_book(),
    default_target: True
