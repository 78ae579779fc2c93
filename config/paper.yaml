# The paper's studies only: its four sweeps (Tables 2-5, the bifurcation and spectrum
# figures), the convergence study and the twelve example points -- no maps, no continuation,
# no alternative readings.  `make paper`, or: snakemake -j2 --configfile config/paper.yaml
# (merged into config/config.yaml, which still defines every study).
only: [kbN, mu, fp, dx, convergence, examples-kbN, examples-mu, examples-fp, examples-dx]
