"""results/ -> Markdown fragments of the replicated paper.  No simulation, no plotting.

Each ``*_md`` function returns one fragment (Markdown with every number filled in) from a
:class:`~cvbvs.report.bookdata.BookData`; :func:`substitutions` gives the numbers the
hand-written chapters quote.  Everything adapts to the studies present: a fragment about a
study, figure or table that does not exist says so instead of referring to it.  One module per
chapter: :mod:`.parameters` (Table 1), :mod:`.convergence`, :mod:`.studies` (one chapter per
swept parameter), :mod:`.claims`, :mod:`.notes`, :mod:`.intro`; :mod:`.prose` holds the
phrases they share.
"""

from .claims import claims_chapter_md, claims_summary_md
from .convergence import convergence_md
from .intro import chapters_md, findings_md
from .notes import grids_md, profiles_md, settings_md, variant_notes_md
from .parameters import (dimensionless_md, frequencies_md, mismatch_md, omega_positions_md,
                         option_effects_md, options_md, table1_md)
from .prose import SYMBOLS, figure_md
from .studies import claims_table_md, study_chapter_md, study_table
from .substitutions import substitutions

__all__ = ["SYMBOLS", "chapters_md", "claims_chapter_md", "claims_summary_md", "claims_table_md",
           "convergence_md", "dimensionless_md", "figure_md", "findings_md", "frequencies_md",
           "grids_md", "mismatch_md", "omega_positions_md", "option_effects_md", "options_md",
           "profiles_md", "settings_md", "study_chapter_md", "study_table", "substitutions",
           "table1_md", "variant_notes_md"]
