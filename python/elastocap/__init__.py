"""elastocap: adhesive contacts between a rigid indenter and a soft elastic solid with surface
tension, after S. Karpitschka, L. van Wijngaarden & J. H. Snoeijer, *Surface tension regularizes
the crack singularity of adhesive contacts*.

In the paper's dimensionless variables (X = x/ℓ, H = hR/ℓ², u = H'), with the surface tension
number S = πγ/(2μℓ), the adhesion number A = (2WR²/(γℓ²))^(1/2) and the load F in units of the
Hertz load:

* :func:`cylinder` and :func:`sphere` solve one contact, given S and exactly one of A and F,
  and return a :class:`Solution` (floats, plus :meth:`Solution.profile` and
  :meth:`Solution.evaluate` giving NumPy arrays of H, u, H'', stress and their error estimates);
* :func:`sweep` solves over log-spaced S and returns a :class:`Sweep` of NumPy arrays;
* :func:`similarity` evaluates the universal edge function 𝓗(ζ) (paper eqs. 12–14);
* in SI units, :func:`contact` (given the load or the contact size), :func:`pulloff` (the
  pull-off force under load or displacement control), :func:`fit` (μ, W and γ from measured
  loads and contact sizes), :func:`force_curve` (the force against the indentation on
  every branch, as an AFM or a nanoindenter measures it) and :func:`fit_force` (μ, γ, W and
  the contact point from a measured force–indentation curve, with Hertz and JKR beside it).

Bad input raises ``ValueError`` with the message of the ``elastocap`` command line (it names
the parameter and its valid range). The solves release the GIL.

>>> import elastocap
>>> sol = elastocap.cylinder(0.01, F=0.0)
>>> sol.given, sol.error_estimate < 1e-9 * sol.A
('F', True)
"""

from ._elastocap import (
    ADHESION_RANGE,
    LOAD_LIMIT,
    STEP_RANGE,
    TENSION_RANGE,
    Profile,
    Similarity,
    Solution,
    Sweep,
    __version__,
    cylinder,
    similarity,
    sphere,
    sweep,
)
from ._physical import (
    Branch,
    Contact,
    ElastocapWarning,
    Fit,
    FitForce,
    ForceCurve,
    ForceFit,
    PullOff,
    contact,
    fit,
    fit_force,
    force_curve,
    pulloff,
)
from . import afm  # noqa: F401  (the submodule elastocap.afm: afmformats datasets to fit_force)

__all__ = [
    "ADHESION_RANGE",
    "LOAD_LIMIT",
    "STEP_RANGE",
    "TENSION_RANGE",
    "Branch",
    "Contact",
    "ElastocapWarning",
    "Fit",
    "FitForce",
    "ForceCurve",
    "ForceFit",
    "Profile",
    "PullOff",
    "Similarity",
    "Solution",
    "Sweep",
    "__version__",
    "contact",
    "cylinder",
    "fit",
    "fit_force",
    "force_curve",
    "pulloff",
    "similarity",
    "sphere",
    "sweep",
]
