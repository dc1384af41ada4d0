"""Physical (SI) units: :func:`contact`, :func:`pulloff`, :func:`fit` and :func:`force_curve`.

Thin wrappers of ``elastocap.physical`` and ``elastocap.fit`` (the Rust library): the results
carry the keys of the CLI's ``contact --json``, ``pulloff --json`` and ``fit --json`` as
attributes, and the warnings the CLI prints on stderr are issued as :class:`ElastocapWarning`.
Lengths in m, loads in N (sphere) or N/m (cylinder), moduli in Pa, γ in N/m, W in J/m².
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, fields
from typing import Any, Dict, Iterable, List, Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _elastocap as _core

__all__ = [
    "Branch",
    "Contact",
    "ElastocapWarning",
    "Fit",
    "FitForce",
    "ForceCurve",
    "ForceFit",
    "PullOff",
    "contact",
    "fit",
    "fit_force",
    "force_curve",
    "pulloff",
]


class ElastocapWarning(UserWarning):
    """A warning of the physical layer (the CLI's ``warning:`` lines), e.g. that (W/γ)^(1/2) is
    not small, or that no stable branch carries the load."""


def _warn(messages: Iterable[str]) -> None:
    for m in messages:
        warnings.warn(m, ElastocapWarning, stacklevel=3)


def _plain(value: Any) -> Any:
    """JSON-like value: tuples and arrays to lists, records to dicts."""
    if isinstance(value, (Branch, PullOff, Fit, ForceCurve, ForceFit, FitForce)):
        return value.as_dict()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


class _Record:
    def as_dict(self) -> Dict[str, Any]:
        """The keys and values of the CLI's ``--json`` output (without ``version``)."""
        return {
            f.name: _plain(getattr(self, f.name))
            for f in fields(self)  # type: ignore[arg-type]
            if not f.name.startswith("_")
        }


@dataclass(frozen=True)
class Branch(_Record):
    """One contact that carries the load: the CLI's ``branches`` entries."""

    contact_size: float
    """Contact size ℓ (m): radius (sphere) or half-width (cylinder)."""
    contact_size_error: float
    """Estimated error of ℓ (m): 0 where ℓ is given, |δf/(df/dℓ)| where the load is."""
    indentation: float
    """Indentation δ (m), into the solid (gauge: :attr:`Contact.indentation_gauge`)."""
    indentation_error: float
    load: float
    """Load f (N, or N/m for the cylinder); negative = tensile."""
    load_error: float
    S: float
    """Surface tension number πγ/(2μℓ)."""
    A: float
    """Adhesion number (2WR²/(γℓ²))^(1/2)."""
    F: float
    """Load in units of the Hertz load."""
    indentation_number: float
    """δ in units of ℓ²/R."""
    load_slope: float
    """df/dℓ."""
    indentation_slope: Optional[float]
    """dδ/dℓ (None for the cylinder without a reference length)."""
    stable_load_control: bool
    stable_displacement_control: Optional[bool]
    branch: str
    """"stable" or "unstable" under load control."""
    regime: str
    """"hertz", "jkr", "crossover" or "liquid"."""
    unknowns: int


@dataclass(frozen=True)
class Contact(Branch):
    """The result of :func:`contact`: the selected contact (the stable one with the largest
    contact size) and every branch, with the material's ω, wetting angle and regime."""

    geometry: str
    given: str
    """"load" or "contact_size"."""
    omega: float
    """Elastocapillary number γ/(μℓ_*)."""
    wetting_angle: float
    """θ (rad), W = γ(1 + cos θ)."""
    wetting_angle_degrees: float
    regime_description: str
    slope_parameter: float
    """(W/γ)^(1/2), assumed small by the theory."""
    small_slope_warning: Optional[str]
    indentation_gauge: str
    multiple_solutions: bool
    branches: Tuple[Branch, ...]
    notes: Tuple[str, ...]
    material: Dict[str, Optional[float]]
    reference_length: Optional[float]
    substrate: Dict[str, Any]
    """``{"kind": "half-space"}`` or ``{"kind": "layer", "thickness": t (m), "base", "poisson"}``."""
    units: Dict[str, str]
    contact_size_ratio: float
    """ℓ/R of the selected contact, assumed small by the theory."""
    validity_warnings: Tuple[str, ...]
    """Every validity warning ((W/γ)^(1/2) or ℓ/R not small), also issued as warnings."""

    @classmethod
    def _from_json(cls, doc: Dict[str, Any]) -> "Contact":
        doc = dict(doc)
        doc["branches"] = tuple(Branch(**b) for b in doc["branches"])
        doc["notes"] = tuple(doc["notes"])
        doc["validity_warnings"] = tuple(doc["validity_warnings"])
        return cls(**doc)


@dataclass(frozen=True)
class PullOff(_Record):
    """The result of :func:`pulloff`."""

    control: str
    """"load" or "displacement"."""
    pull_off_force: float
    """The pull-off force (N, or N/m); negative = tensile."""
    pull_off_force_error: float
    relative_error: float
    contact_size_at_pull_off: float
    contact_size_error: float
    indentation_at_pull_off: Optional[float]
    indentation_at_pull_off_error: Optional[float]
    """Estimated absolute error of ``indentation_at_pull_off`` (m), where computed."""
    S: float
    A: float
    F: Optional[float]
    omega: float
    jkr_pull_off_force: float
    """JKR value under load control: sphere −(3/2)πWR, cylinder −3(πμW²R/4)^(1/3)."""
    ratio_to_jkr: float
    liquid_asymptote: bool
    """Whether the pull-off lies beyond S = 1e6 (load from the liquid asymptote)."""
    load_unit: str
    geometry: str
    liquid_pull_off_force: float
    wetting_angle: float
    material: Dict[str, Optional[float]]
    reference_length: Optional[float]
    substrate: Dict[str, Any]
    """As :attr:`Contact.substrate`."""
    slope_parameter: float
    """(W/γ)^(1/2), assumed small by the theory."""
    contact_size_ratio: float
    """ℓ/R at pull-off, assumed small by the theory."""
    validity_warnings: Tuple[str, ...]
    """Every validity warning ((W/γ)^(1/2) or ℓ/R not small), also issued as warnings."""


@dataclass(frozen=True, eq=False)
class Fit(_Record):
    """The result of :func:`fit`: the fitted μ, W (and γ) with standard errors, the
    correlation matrix and the residuals (NumPy arrays), the scatter model and the covariance
    method of the standard errors."""

    geometry: str
    radius: float
    points: int
    shear_modulus: float
    shear_modulus_error: Optional[float]
    work_of_adhesion: float
    work_of_adhesion_error: Optional[float]
    surface_tension: float
    surface_tension_error: Optional[float]
    """None when γ was fixed."""
    surface_tension_fixed: bool
    parameters: Tuple[str, ...]
    correlation: np.ndarray
    load_rms: float
    indentation_rms: Optional[float]
    load_residuals: np.ndarray
    """f(ℓ_i) − P_i."""
    indentation_residuals: Optional[np.ndarray]
    omega: float
    wetting_angle: float
    evaluations: int
    warnings: Tuple[str, ...]
    model_load: np.ndarray
    """Model loads at the measured contact sizes (the CLI's ``--out`` column)."""
    model_indentation: Optional[np.ndarray]
    scatter: str
    """The scatter model of the weights: "absolute" (unweighted), "relative" (proportional to
    the model value) or "error_bars" (the given error bars; a χ² fit)."""
    covariance: str
    """The method of the standard errors: "classical" (s² (JᵀWJ)⁻¹), "hc3" (the
    heteroscedasticity-consistent sandwich) or "error_bars" ((JᵀWJ)⁻¹)."""
    error_columns: Tuple[str, ...]
    """The error bars that weighted the fit, e.g. ("load_error",)."""
    dof: int
    """Degrees of freedom: residuals minus fitted parameters."""
    chi2: Optional[float]
    """With error bars: χ² at the optimum."""
    chi2_per_dof: Optional[float]
    chi2_p_value: Optional[float]
    """With error bars: the probability of a χ² at least this large."""
    load_scatter: Optional[float]
    """Without error bars: the estimated load scatter (N or N/m for "absolute", a fraction of
    the load for "relative")."""
    indentation_scatter: Optional[float]
    load_sigma: np.ndarray
    """The standard deviation of each load that the fit assumed."""
    indentation_sigma: Optional[np.ndarray]
    undetermined_parameters: Tuple[str, ...]
    """The parameters the data do not determine (relative standard error above 100 %)."""
    strong_correlations: Tuple[Dict[str, Any], ...]
    """The pairs correlated above 0.99 in magnitude: ``{"parameters": [a, b], "correlation":
    ρ}``."""
    heteroscedasticity_p_value: Optional[float]
    """"absolute" scatter: the p-value of a test of a load scatter that grows with the load."""
    reweightings: int
    substrate: Dict[str, Any]
    """The substrate of the model: ``{"kind": "half-space"}`` or ``{"kind": "layer",
    "thickness": t (m), "base": "bonded" | "sliding", "poisson": ν}`` (as
    :attr:`Contact.substrate`)."""
    _step: Optional[float] = None

    def curve(self, contact_size: ArrayLike) -> Tuple[NDArray[np.float64], Optional[NDArray[np.float64]]]:
        """The fitted model's load (and, if indentations were fitted, indentation) at the
        contact sizes ``contact_size`` (m, array_like): the CLI's ``--curve-out`` (on a layer
        one solve per size)."""
        sizes = np.asarray(contact_size, dtype=float)
        layer = self.substrate if self.substrate.get("kind") == "layer" else {}
        load, ind = _core._model_curve(
            self.geometry, self.radius, self.shear_modulus, self.surface_tension,
            self.work_of_adhesion, sizes.ravel().tolist(), self.model_indentation is not None,
            self._step, layer.get("thickness"), layer.get("base"), layer.get("poisson"),
        )
        shape = sizes.shape
        model_load = np.array(load, dtype=float).reshape(shape)
        return model_load, None if ind is None else np.array(ind, dtype=float).reshape(shape)


def contact(
    geometry: str,
    *,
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
) -> Contact:
    """A contact in SI units (the CLI's ``contact``): given the load ``load`` (N, or N/m for
    the cylinder) or the contact size ``contact_size`` (m), every solution with its stability,
    the indentation, S, A, F, ω, the wetting angle and the regime.

    Parameters
    ----------
    geometry : {"sphere", "cylinder"}
    radius : float
        Indenter radius R (m).
    surface_tension, work_of_adhesion : float
        γ (N/m) and W = γ(1 + cos θ) (J/m²), 0 < W ≤ 2γ.
    shear_modulus, youngs_modulus : float
        Exactly one: μ (Pa), or Young's modulus E (Pa) mapped to μ = E/(4(1 − ν²)).
    poisson : float, optional
        ν in (−1, 0.5] with ``youngs_modulus`` (default 0.5).
    load, contact_size : float
        Exactly one.
    reference_length : float, optional
        Cylinder: distance L (m) of the far-field reference point of the indentation.
    step : float, optional
        Sinc step h of the solver, in [0.05, 0.6].
    thickness : float, optional
        An elastic layer of thickness t (m) on a rigid base instead of the half-space (cylinder
        and sphere; docs/layers.md). Its Poisson ratio is ``poisson`` (0.5 with
        ``shear_modulus``).
    base : {"bonded", "sliding"}, optional
        The layer's interface with its base (default "bonded"); needs ``thickness``.

    Raises
    ------
    ValueError
        Bad input (the library's message, as the CLI's) or no contact carries the load.
    """
    doc, warns = _core._contact(
        geometry, radius, surface_tension, work_of_adhesion, shear_modulus, youngs_modulus,
        poisson, load, contact_size, reference_length, step, thickness, base,
    )
    _warn(warns)
    return Contact._from_json(doc)


def pulloff(
    geometry: str,
    *,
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
) -> PullOff:
    """The pull-off force (the CLI's ``pulloff``) under ``control`` = "load" (minimum of the
    load over the family of contacts) or "displacement" (load at the minimum of the
    indentation; the cylinder needs ``reference_length``). Material arguments as for
    :func:`contact`.

    Raises
    ------
    ValueError
        Bad input (the library's message, as the CLI's) or no pull-off in the solver's range.
    """
    doc, warns = _core._pulloff(
        geometry, radius, surface_tension, work_of_adhesion, shear_modulus, youngs_modulus,
        poisson, control, reference_length, step, thickness, base,
    )
    _warn(warns)
    doc = dict(doc)
    doc["validity_warnings"] = tuple(doc["validity_warnings"])
    return PullOff(**doc)


def _column(name: str, values: ArrayLike) -> List[float]:
    a = np.asarray(values, dtype=float)
    if a.ndim != 1:
        raise ValueError(f"invalid {name}: must be a 1-D array of numbers, got shape {a.shape}")
    return [float(v) for v in a]


def fit(
    geometry: str,
    load: ArrayLike,
    contact_size: ArrayLike,
    indentation: Optional[ArrayLike] = None,
    *,
    radius: float,
    surface_tension: Optional[float] = None,
    step: Optional[float] = None,
    load_error: Optional[ArrayLike] = None,
    indentation_error: Optional[ArrayLike] = None,
    contact_size_error: Optional[ArrayLike] = None,
    scatter: Optional[str] = None,
    covariance: Optional[str] = None,
    thickness: Optional[float] = None,
    base: Optional[str] = None,
    poisson: Optional[float] = None,
) -> Fit:
    """Least-squares fit of measured loads ``load`` (N, or N/m) at contact sizes
    ``contact_size`` (m), and optionally indentations (m, sphere), for μ, W and, unless
    ``surface_tension`` is given, γ (the CLI's ``fit``).

    Parameters
    ----------
    load_error, indentation_error, contact_size_error : array_like, optional
        Error bars (standard deviations, the CLI's error columns): with them the fit minimises
        χ² (``load_error`` > 0 is then required, and ``indentation_error`` > 0 with
        indentations; the contact-size errors, ≥ 0, are propagated through the model's slopes)
        and reports ``chi2_per_dof``.
    scatter : {"absolute", "relative"}, optional
        The scatter model without error bars (default "absolute": the same at every point,
        unweighted, as before; "relative": proportional to the load).
    covariance : {"classical", "hc3", "error_bars"}, optional
        The standard errors (default: "error_bars" with error bars, else "classical").
    thickness : float, optional
        An elastic layer of thickness t (m) on a rigid base instead of the half-space (cylinder
        and sphere; docs/layers.md): every point's T = t/ℓ must be in [0.01, 1e4]. The fit
        solves the layer at each point's T (seconds to tens of seconds).
    base : {"bonded", "sliding"}, optional
        The layer's interface with its base (default "bonded"); needs ``thickness``.
    poisson : float, optional
        The layer's Poisson ratio ν, [0, 0.49] or 0.5 (default 0.5; the fitted μ is then the
        shear modulus, else the effective modulus E/(4(1 − ν²))); needs ``thickness``.

    Raises
    ------
    ValueError
        Bad input (the library's message, as the CLI's) or a failed fit.
    """
    def optional(name: str, values: Optional[ArrayLike]) -> Optional[List[float]]:
        return None if values is None else _column(name, values)

    doc = _core._fit(
        geometry, radius, _column("load (data)", load),
        _column("contact_size (data, m)", contact_size),
        optional("indentation (data)", indentation),
        surface_tension, step,
        optional("load_error (data)", load_error),
        optional("indentation_error (data)", indentation_error),
        optional("contact_size_error (data)", contact_size_error),
        scatter, covariance, thickness, base, poisson,
    )
    _warn(doc["warnings"])
    doc = dict(doc)
    for key in ["load_residuals", "model_load", "load_sigma"]:
        doc[key] = np.array(doc[key], dtype=float)
    for key in ["indentation_residuals", "model_indentation", "indentation_sigma"]:
        if doc[key] is not None:
            doc[key] = np.array(doc[key], dtype=float)
    doc["correlation"] = np.array(doc["correlation"], dtype=float)
    for key in ["parameters", "warnings", "error_columns", "undetermined_parameters",
                "strong_correlations"]:
        doc[key] = tuple(doc[key])
    doc["substrate"] = dict(doc["substrate"])
    return Fit(**doc, _step=step)


# the per-point keys of ``force-curve --json`` and their NumPy dtypes
_POINT_FLOATS = (
    "indentation", "force", "force_error", "load_error", "indentation_error", "contact_size",
    "contact_size_error", "stiffness", "load_slope", "indentation_slope", "S", "A", "F",
)
_POINT_BOOLS = ("stable_load_control", "stable_displacement_control")


@dataclass(frozen=True, eq=False)
class ForceCurve:
    """The result of :func:`force_curve`: the points of the CLI's ``force-curve --json`` as
    NumPy arrays (one entry per point, ordered by contact size; on a segment where δ decreases
    with ℓ the indentations decrease), the segments, the marked points and the notes."""

    indentation: NDArray[np.float64]
    """The imposed indentations δ (m)."""
    force: NDArray[np.float64]
    """The force f(δ) (N, or N/m)."""
    force_error: NDArray[np.float64]
    """Estimated absolute error of the force at the indentation: σ_f + |df/dδ| σ_δ + the
    linearisation of the root (docs/physical-units.md)."""
    load_error: NDArray[np.float64]
    indentation_error: NDArray[np.float64]
    contact_size: NDArray[np.float64]
    contact_size_error: NDArray[np.float64]
    stiffness: NDArray[np.float64]
    """df/dδ (N/m, or N/m²)."""
    load_slope: NDArray[np.float64]
    indentation_slope: NDArray[np.float64]
    S: NDArray[np.float64]
    A: NDArray[np.float64]
    F: NDArray[np.float64]
    stable_load_control: NDArray[np.bool_]
    stable_displacement_control: NDArray[np.bool_]
    segment: NDArray[np.int64]
    """The segment of monotone δ(ℓ) of each point (0: the smallest contacts)."""
    regime: Tuple[str, ...]
    segments: Tuple[Dict[str, Any], ...]
    marks: Dict[str, Dict[str, Any]]
    """The pull-off and jump-in points by kind: "pull_off_load", "pull_off_displacement",
    "jump_in_load", "jump_in_displacement" (those that exist)."""
    indentations: NDArray[np.float64]
    """The requested indentations (the grid)."""
    notes: Tuple[str, ...]
    geometry: str
    omega: Optional[float]
    slope_parameter: float
    contact_size_ratio: float
    validity_warnings: Tuple[str, ...]
    indentation_gauge: str
    material: Dict[str, Optional[float]]
    reference_length: Optional[float]
    substrate: Dict[str, Any]
    units: Dict[str, str]
    _doc: Dict[str, Any]

    def as_dict(self) -> Dict[str, Any]:
        """The keys and values of the CLI's ``--json`` output (without ``version`` and
        ``plot``)."""
        return _plain(self._doc)

    @classmethod
    def _from_json(cls, doc: Dict[str, Any]) -> "ForceCurve":
        pts = doc["points"]
        arrays: Dict[str, Any] = {
            k: np.array([p[k] for p in pts], dtype=np.float64) for k in _POINT_FLOATS
        }
        arrays.update({k: np.array([p[k] for p in pts], dtype=bool) for k in _POINT_BOOLS})
        arrays["segment"] = np.array([p["segment"] for p in pts], dtype=np.int64)
        arrays["regime"] = tuple(p["regime"] for p in pts)
        return cls(
            **arrays,
            segments=tuple(dict(s) for s in doc["segments"]),
            marks={m["kind"]: dict(m) for m in doc["marks"]},
            indentations=np.array(doc["indentations"], dtype=np.float64),
            notes=tuple(doc["notes"]),
            geometry=doc["geometry"],
            omega=doc["omega"],
            slope_parameter=doc["slope_parameter"],
            contact_size_ratio=doc["contact_size_ratio"],
            validity_warnings=tuple(doc["validity_warnings"]),
            indentation_gauge=doc["indentation_gauge"],
            material=dict(doc["material"]),
            reference_length=doc["reference_length"],
            substrate=dict(doc["substrate"]),
            units=dict(doc["units"]),
            _doc=doc,
        )


def force_curve(
    geometry: str,
    *,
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
) -> ForceCurve:
    """The force against the indentation (the CLI's ``force-curve``) at ``points`` equally
    spaced indentations in [``indentation_min``, ``indentation_max``] (m) on every branch,
    with the stability under load and displacement control, the pull-off and jump-in points
    (``marks``) and an error estimate per value. ``work_of_adhesion`` may be 0 (Hertz with
    surface tension); the cylinder needs ``reference_length`` or ``thickness``. Material and
    solver arguments as for :func:`contact`. ``threads`` (in [1, 256]) computes the independent
    points on that many threads (the GIL is released; the result does not depend on it).

    Raises
    ------
    ValueError
        Bad input (the library's message, naming the parameter and its valid range).
    """
    doc, warns = _core._force_curve(
        geometry, radius, surface_tension, work_of_adhesion, indentation_min, indentation_max,
        points, shear_modulus, youngs_modulus, poisson, reference_length, step, thickness, base,
        threads,
    )
    _warn(warns)
    return ForceCurve._from_json(dict(doc))


@dataclass(frozen=True)
class ForceFit(_Record):
    """One fit of a force–indentation curve (:attr:`FitForce.elastocapillary`,
    :attr:`FitForce.hertz`, :attr:`FitForce.jkr`): the parameters with standard errors (None
    where fixed or set by the model), the correlations, the residuals (NumPy arrays) and the
    statistics."""

    model: str
    """"elastocapillary", "hertz" (γ = W = 0) or "jkr" (γ = 0)."""
    shear_modulus: float
    """μ (Pa)."""
    shear_modulus_error: Optional[float]
    youngs_modulus: float
    """E = 4(1 − ν²)μ (Pa) with :attr:`FitForce.poisson`."""
    youngs_modulus_error: Optional[float]
    surface_tension: float
    """γ (N/m): fitted, fixed, or 0 (Hertz, JKR)."""
    surface_tension_error: Optional[float]
    surface_tension_fixed: bool
    work_of_adhesion: float
    """W (J/m²): fitted, fixed, or 0 (Hertz)."""
    work_of_adhesion_error: Optional[float]
    work_of_adhesion_fixed: bool
    contact_point: float
    """δ₀ (m) in the data's indentation: the model indentation is δ − δ₀."""
    contact_point_error: Optional[float]
    parameters: Tuple[str, ...]
    """The fitted parameters, in the order of :attr:`correlation`."""
    correlation: np.ndarray
    model_force: np.ndarray
    """Model forces at the data (N)."""
    residuals: np.ndarray
    """f_i − P_i (N)."""
    contact_size: np.ndarray
    """Contact radius of each point (m; 0 off contact)."""
    in_contact: int
    rms: float
    force_scatter: float
    """Estimated force scatter (Σ r²/(m − p))^(1/2) (N)."""
    residual_sum_of_squares: float
    dof: int
    aic: float
    """Akaike's criterion m ln(Σ r²/m) + 2p: lower is better (compare the models)."""
    evaluations: int
    gradient_cosine: float
    """The gradient test at the optimum: the largest cosine between the residual and a column
    of the Jacobian (at most 1e-6)."""
    undetermined_parameters: Tuple[str, ...]
    """The parameters the data do not determine (relative standard error above 100 %)."""
    strong_correlations: Tuple[Dict[str, Any], ...]
    """Pairs correlated above 0.99 in magnitude: ``{"parameters": [a, b], "correlation": ρ}``."""
    warnings: Tuple[str, ...]

    @classmethod
    def _from_json(cls, doc: Dict[str, Any]) -> "ForceFit":
        doc = dict(doc)
        for key in ["correlation", "model_force", "residuals", "contact_size"]:
            doc[key] = np.array(doc[key], dtype=float)
        for key in ["parameters", "undetermined_parameters", "strong_correlations", "warnings"]:
            doc[key] = tuple(doc[key])
        return cls(**doc)


@dataclass(frozen=True)
class FitForce(_Record):
    """The result of :func:`fit_force`: the elastocapillary fit and, beside it, the Hertz and
    JKR fits of the same data (the CLI's ``fit-force --json``)."""

    geometry: str
    radius: float
    segment: str
    """"approach" or "retract"."""
    points: int
    poisson: float
    """The Poisson ratio of the reported Young's moduli."""
    indentation: np.ndarray
    force: np.ndarray
    elastocapillary: ForceFit
    hertz: Optional[ForceFit]
    """None if the Hertz fit failed (see :attr:`notes`)."""
    jkr: Optional[ForceFit]
    """None if the JKR fit failed, or is the Hertz fit (``work_of_adhesion=0``)."""
    shear_modulus_bias: Dict[str, Optional[float]]
    """``{"hertz": μ_H/μ − 1, "jkr": μ_JKR/μ − 1}``: the bias of ignoring surface tension."""
    notes: Tuple[str, ...]


def fit_force(
    indentation: ArrayLike,
    force: ArrayLike,
    *,
    radius: float,
    geometry: str = "sphere",
    surface_tension: Optional[float] = None,
    work_of_adhesion: Optional[float] = None,
    segment: str = "approach",
    shear_modulus_start: Optional[float] = None,
    poisson: Optional[float] = None,
    step: Optional[float] = None,
) -> FitForce:
    """Least-squares fit of a measured force–indentation curve (the CLI's ``fit-force``):
    forces ``force`` (N) at indentations ``indentation`` (m, any origin: the contact point is
    fitted) of one segment, for μ, γ (unless ``surface_tension`` is given), W (unless
    ``work_of_adhesion`` is given; 0 for an approach curve without adhesion) and the contact
    point, with the Hertz and JKR fits beside it.

    Parameters
    ----------
    segment : {"approach", "retract"}
        The branch the data follow: the approach (force 0 before contact) or the retract (the
        stable branch down to the pull-off, force 0 beyond).
    shear_modulus_start : float, optional
        A start for μ (Pa); default from the Hertz linearisation.
    poisson : float, optional
        ν of the reported Young's moduli E = 4(1 − ν²)μ (default 0.5).

    Raises
    ------
    ValueError
        Bad input (the library's message, as the CLI's), or a fit that did not converge.
    """
    doc = dict(_core._fit_force(
        _column("indentation (data, m)", indentation), _column("force (data, N)", force),
        radius, geometry, surface_tension, work_of_adhesion, segment, shear_modulus_start,
        poisson, step,
    ))
    fits = {}
    for key in ["elastocapillary", "hertz", "jkr"]:
        if doc[key] is not None:
            fits[key] = ForceFit._from_json(doc[key])
            _warn(f"{key} fit: {w}" for w in fits[key].warnings)
        doc[key] = fits.get(key)
    for key in ["indentation", "force"]:
        doc[key] = np.array(doc[key], dtype=float)
    doc["notes"] = tuple(doc["notes"])
    doc["shear_modulus_bias"] = dict(doc["shear_modulus_bias"])
    return FitForce(**doc)
