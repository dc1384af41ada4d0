"""Type stubs of the compiled core `elastocap._elastocap` (re-exported by `elastocap`)."""

from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, final

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str
#: Supported range of the surface tension number S.
TENSION_RANGE: Tuple[float, float]
#: Supported range of the adhesion number A.
ADHESION_RANGE: Tuple[float, float]
#: Supported bound of |F|.
LOAD_LIMIT: float
#: Range of the sinc step h (``step=``).
STEP_RANGE: Tuple[float, float]

_F64 = NDArray[np.float64]

@final
class Profile:
    """Fields at a set of points, NumPy arrays of one shape (the CLI's profile CSV columns)."""

    X: _F64
    """X = x/ℓ."""
    X_minus_1: _F64
    """X − 1, exact (negative inside the contact)."""
    inside: NDArray[np.bool_]
    """True inside the contact (X < 1)."""
    H: _F64
    """Surface height H = hR/ℓ²."""
    u: _F64
    """Slope u = H'."""
    H2: _F64
    """Curvature H'' (1 inside the contact)."""
    stress: _F64
    """Normal stress in units of μℓ/R."""
    H_error: _F64
    u_error: _F64
    H2_error: _F64
    stress_error: _F64
    @property
    def region(self) -> NDArray[np.str_]:
        """"inside" / "outside" for each point."""
    def as_dict(self) -> Dict[str, NDArray[Any]]:
        """The CSV columns, in order, as a dict of arrays."""
    def __len__(self) -> int: ...

@final
class Solution:
    """A solved contact (the keys of the CLI's ``--json`` as attributes)."""

    @property
    def geometry(self) -> Literal["cylinder", "sphere"]: ...
    @property
    def substrate(self) -> Dict[str, Any]:
        """``{"kind": "half-space"}`` or ``{"kind": "layer", "thickness", "base", "poisson"}``."""
    @property
    def S(self) -> float:
        """Surface tension number."""
    @property
    def A(self) -> float:
        """Adhesion number (given or computed)."""
    @property
    def F(self) -> float:
        """Load in units of the Hertz load (given or computed)."""
    @property
    def given(self) -> Literal["A", "F"]: ...
    @property
    def u_edge(self) -> float:
        """Edge slope u(1⁺) = 1 − A."""
    @property
    def indentation(self) -> float:
        """δ = −H(0) in units of ℓ²/R."""
    @property
    def edge_height(self) -> float:
        """H(1)."""
    @property
    def indentation_error(self) -> float:
        """Estimated absolute error of ``indentation``."""
    @property
    def edge_height_error(self) -> float:
        """Estimated absolute error of ``edge_height``."""
    @property
    def error_estimate(self) -> float:
        """Estimated absolute error of the computed number."""
    @property
    def relative_error_estimate(self) -> Optional[float]:
        """``error_estimate`` relative to the computed number (None where it is zero)."""
    @property
    def decay_residual(self) -> float: ...
    @property
    def unknowns(self) -> int: ...
    @property
    def step(self) -> float:
        """The sinc step h used."""
    @property
    def height_gauge(self) -> str: ...
    @property
    def units(self) -> Dict[str, str]: ...
    def profile(self, points: int = 401) -> Profile:
        """The CLI's profile: ``points`` in [2, 1000000]."""
    def evaluate(self, X: ArrayLike) -> Profile:
        """Fields at X ≥ 0, X ≠ 1 (float or array; the result has the shape of X)."""
    def evaluate_gap(self, X_minus_1: ArrayLike) -> Profile:
        """Fields outside the contact at X − 1 > 0, given exactly."""
    def as_dict(self) -> Dict[str, Any]:
        """The CLI's ``--json`` keys (without ``profile`` and ``version``)."""

@final
class Sweep:
    """Result of :func:`sweep`: 1-D arrays, one entry per S (the CLI's sweep CSV columns)."""

    geometry: Literal["cylinder", "sphere"]
    given: Literal["A", "F"]
    step: float
    S: _F64
    A: _F64
    F: _F64
    error_estimate: _F64
    u_edge: _F64
    indentation: _F64
    unknowns: NDArray[np.int64]
    indentation_error: _F64
    def as_dict(self) -> Dict[str, NDArray[Any]]: ...
    def __len__(self) -> int: ...

@final
class Similarity:
    """Result of :func:`similarity`: arrays of the shape of ``zeta`` and two constants."""

    zeta: _F64
    H: _F64
    H1: _F64
    H2: _F64
    H_error: _F64
    H1_error: _F64
    H2_error: _F64
    log_constant: float
    """c = lim [𝓗''(ζ) + ln ζ] (= 1 − γ − ln π)."""
    asymptote_coefficient: float
    """lim −π√ζ 𝓗'(ζ) (= 1)."""
    def as_dict(self) -> Dict[str, Any]: ...

def cylinder(
    S: float,
    A: Optional[float] = None,
    F: Optional[float] = None,
    *,
    step: Optional[float] = None,
    layer: Optional[float] = None,
    base: Optional[Literal["bonded", "sliding"]] = None,
    poisson: Optional[float] = None,
) -> Solution:
    """Solve the cylinder contact (paper eq. 9) given S and exactly one of A and F.

    Raises ValueError for bad input (the CLI's message), both or neither of A and F, or no
    solution.
    """

def sphere(
    S: float,
    A: Optional[float] = None,
    F: Optional[float] = None,
    *,
    step: Optional[float] = None,
    layer: Optional[float] = None,
    base: Optional[Literal["bonded", "sliding"]] = None,
    poisson: Optional[float] = None,
) -> Solution:
    """Solve the sphere contact (axisymmetric) given S and exactly one of A and F."""

def sweep(
    geometry: Literal["cylinder", "sphere"],
    S_min: float,
    S_max: float,
    points: int,
    A: Optional[float] = None,
    F: Optional[float] = None,
    *,
    threads: int = 1,
    step: Optional[float] = None,
    layer: Optional[float] = None,
    base: Optional[Literal["bonded", "sliding"]] = None,
    poisson: Optional[float] = None,
) -> Sweep:
    """Solve over ``points`` log-spaced S in [S_min, S_max] at fixed A or F."""

def similarity(zeta: Optional[ArrayLike] = None) -> Similarity:
    """𝓗, 𝓗', 𝓗'' at ζ ≥ 0 (float or array; default 1e-6 … 1e6)."""

# The physical layer's raw entry points; use elastocap.contact / pulloff / fit (_physical.py).
def _contact(
    geometry: str,
    radius: float,
    surface_tension: float,
    work_of_adhesion: float,
    shear_modulus: Optional[float] = None,
    youngs_modulus: Optional[float] = None,
    poisson: Optional[float] = None,
    load: Optional[float] = None,
    contact_size: Optional[float] = None,
    reference_length: Optional[float] = None,
    step: Optional[float] = None,
    thickness: Optional[float] = None,
    base: Optional[str] = None,
) -> Tuple[Dict[str, Any], List[str]]: ...
def _pulloff(
    geometry: str,
    radius: float,
    surface_tension: float,
    work_of_adhesion: float,
    shear_modulus: Optional[float] = None,
    youngs_modulus: Optional[float] = None,
    poisson: Optional[float] = None,
    control: str = "load",
    reference_length: Optional[float] = None,
    step: Optional[float] = None,
    thickness: Optional[float] = None,
    base: Optional[str] = None,
) -> Tuple[Dict[str, Any], List[str]]: ...
def _fit(
    geometry: str,
    radius: float,
    load: Sequence[float],
    contact_size: Sequence[float],
    indentation: Optional[Sequence[float]] = None,
    surface_tension: Optional[float] = None,
    step: Optional[float] = None,
    load_error: Optional[Sequence[float]] = None,
    indentation_error: Optional[Sequence[float]] = None,
    contact_size_error: Optional[Sequence[float]] = None,
    scatter: Optional[str] = None,
    covariance: Optional[str] = None,
    thickness: Optional[float] = None,
    base: Optional[str] = None,
    poisson: Optional[float] = None,
) -> Dict[str, Any]: ...
def _force_curve(
    geometry: str,
    radius: float,
    surface_tension: float,
    work_of_adhesion: float,
    indentation_min: float,
    indentation_max: float,
    points: int = 101,
    shear_modulus: Optional[float] = None,
    youngs_modulus: Optional[float] = None,
    poisson: Optional[float] = None,
    reference_length: Optional[float] = None,
    step: Optional[float] = None,
    thickness: Optional[float] = None,
    base: Optional[str] = None,
    threads: int = 1,
) -> Tuple[Dict[str, Any], List[str]]: ...
def _model_curve(
    geometry: str,
    radius: float,
    shear_modulus: float,
    surface_tension: float,
    work_of_adhesion: float,
    contact_size: Sequence[float],
    indentation: bool = False,
    step: Optional[float] = None,
    thickness: Optional[float] = None,
    base: Optional[str] = None,
    poisson: Optional[float] = None,
) -> Tuple[List[float], Optional[List[float]]]: ...
def _fit_force(
    indentation: Sequence[float],
    force: Sequence[float],
    radius: float,
    geometry: str = "sphere",
    surface_tension: Optional[float] = None,
    work_of_adhesion: Optional[float] = None,
    segment: str = "approach",
    shear_modulus_start: Optional[float] = None,
    poisson: Optional[float] = None,
    step: Optional[float] = None,
) -> Dict[str, Any]: ...
