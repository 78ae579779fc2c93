"""Analysis layer of cvbvs: spectra, motion classification, Lyapunov exponents and the paper's
Tables 2-5.

Every analysis takes arrays or datasets, never the CVBVS model, so each one is validated on
systems with known answers (Lorenz, forced Duffing, forced van der Pol, synthetic signals;
their integrator and the general Benettin algorithm are test code, in tests/):

* :mod:`.spectrum` -- amplitude spectrum and main frequency components (f/3, 2f, 5f/2, ...);
* :mod:`.classify` -- period-k / quasi-periodic / chaotic / unbounded / transient / undecided;
* :mod:`.lyapunov` -- the largest Lyapunov exponent and its convergence from the kernel's
  log growth factors;
* :mod:`.tables` -- Tables 2-5: ranges, CSV/Markdown, the paper's rows and a comparison;
* :mod:`.study` -- the per-value analysis of a whole study dataset.

Submodules load on use.
"""

__all__ = ["frequency_components", "analyse_study", "parse_paper_tables",
           "merge_ranges"]  # the classifier: cvbvs.analysis.classify.classify


def __getattr__(name):
    if name == "frequency_components":
        from .spectrum import frequency_components

        return frequency_components
    if name == "analyse_study":
        from .study import analyse_study

        return analyse_study
    if name in ("parse_paper_tables", "merge_ranges"):
        from . import tables

        return getattr(tables, name)
    raise AttributeError(name)
