"""cvbvs: a verified, fast replication of Zhou et al. (2016), the coupled vehicle-bridge
vibration system (CVBVS) on a cubic nonlinear foundation.

Layers (lower never imports upper): profile -> dimensionless -> galerkin/model -> integrate
-> simulate -> dataset/cli; analysis and plots take datasets, never the model.  Importing the
package loads numpy but not numba or scipy (a per-value job stays lean).

Note: ``cvbvs.solve.simulate`` is the function; import the module's other names with
``from cvbvs.solve.simulate import run, RunSettings``.
"""

__version__ = "0.1.0"

from .model.profile import load_profile
from .solve.simulate import RunSettings, simulate

__all__ = ["simulate", "load_profile", "RunSettings", "__version__"]
