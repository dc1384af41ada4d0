"""AFM force–distance data (as `afmformats <https://pypi.org/project/afmformats/>`_ reads them)
to the indentation and force that :func:`elastocap.fit_force` fits.

afmformats gives each force–distance dataset (``afmformats.load_data(path)`` returns a list of
``AFMForceDistance``) the columns ``"force"`` (N), ``"height (measured)"`` or
``"height (piezo)"`` (m: the height of the cantilever's base, which decreases as the probe
approaches the sample), optionally ``"tip position"`` (m, computed by afmformats or nanite) and
``"segment"`` (``False`` approach, ``True`` retract), and the metadata ``"spring constant"``
(N/m).

**Conversion.** A force ``F`` bends the cantilever by ``d = F/k`` (a repulsive force bends it
away from the sample), so the tip sits at

    z_tip = z_height − F/k

(afmformats' and nanite's ``"tip position"``). Pressed into the sample past the contact point
``z_c``, the tip has indented it by ``δ = z_c − z_tip``. The contact point is a parameter of
:func:`elastocap.fit_force` (it fits ``δ = δ_measured − δ_0``), so the indentation handed to it
is ``δ_measured = −z_tip``, of any origin; the fitted contact point is then ``δ_0 = −z_c``. No
other correction is made: the force is taken as the instrument reports it (calibrated with its
sensitivity and spring constant), a baseline offset or tilt of the force must be removed before.

>>> import numpy as np
>>> data = {"force": np.array([0.0, 1e-9]), "tip position": np.array([2e-6, 1.9e-6]),
...         "segment": np.array([False, False])}
>>> ind, force = indentation_and_force(data, "approach")
>>> ind.tolist(), force.tolist()
([-2e-06, -1.9e-06], [0.0, 1e-09])
"""

from typing import Any, Optional, Tuple

import numpy as np

from ._physical import FitForce, fit_force

__all__ = ["indentation_and_force", "fit_afm"]

_SEGMENTS = {"approach": False, "retract": True}


def _has(dataset: Any, column: str) -> bool:
    try:
        return column in dataset
    except TypeError:
        return False


def _spring_constant(dataset: Any, given: Optional[float]) -> Optional[float]:
    if given is not None:
        k = float(given)
    else:
        # afmformats' MetaData raises MetaDataMissingError (a BaseException) for a valid key
        # without a value: ask whether it is there first
        meta = getattr(dataset, "metadata", None)
        if meta is None or "spring constant" not in meta:
            return None
        k = float(meta["spring constant"])
    if not (np.isfinite(k) and k > 0):
        raise ValueError(
            f"invalid spring_constant (cantilever spring constant, N/m) = {k}: need a finite "
            "value > 0")
    return k


def indentation_and_force(
    dataset: Any,
    segment: str = "approach",
    *,
    spring_constant: Optional[float] = None,
    height: Optional[str] = None,
) -> Tuple[np.ndarray, np.ndarray]:
    """The indentation ``δ_measured = −z_tip`` (m, any origin: module docs) and the force (N) of
    one segment of a force–distance dataset, in the recorded order.

    Parameters
    ----------
    dataset : afmformats.AFMForceDistance or dict-like
        Columns ``"force"``, ``"segment"`` and either ``"tip position"`` or a height column
        (``"height (measured)"``, else ``"height (piezo)"``, or the one named by ``height``).
    segment : {"approach", "retract"}
        Which segment.
    spring_constant : float, optional
        k (N/m) for ``z_tip = z_height − F/k`` when the dataset has no ``"tip position"``
        (default: the dataset's metadata ``"spring constant"``).
    height : str, optional
        The height column to use (and to prefer over ``"tip position"``).

    Raises
    ------
    ValueError
        A column or the spring constant is missing, a value is not finite, or the segment is
        empty.
    """
    if segment not in _SEGMENTS:
        raise ValueError(
            f"invalid segment {segment!r}: need \"approach\" or \"retract\"")
    for column in ["force", "segment"]:
        if not _has(dataset, column):
            raise ValueError(f"the dataset has no {column!r} column (an afmformats "
                             "force-distance dataset has 'force' and 'segment')")
    mask = np.asarray(dataset["segment"]).astype(bool) == _SEGMENTS[segment]
    if not mask.any():
        raise ValueError(f"the dataset has no {segment} segment (no row with segment = "
                         f"{_SEGMENTS[segment]})")
    force = np.asarray(dataset["force"], dtype=np.float64)[mask]
    if height is None and _has(dataset, "tip position"):
        tip = np.asarray(dataset["tip position"], dtype=np.float64)[mask]
    else:
        names = [height] if height is not None else ["height (measured)", "height (piezo)"]
        column = next((c for c in names if _has(dataset, c)), None)
        if column is None:
            raise ValueError(
                f"the dataset has none of the columns {names + ['tip position']}: the tip's "
                "position cannot be computed")
        k = _spring_constant(dataset, spring_constant)
        if k is None:
            raise ValueError(
                "the spring constant is unknown (no metadata 'spring constant'): pass "
                "spring_constant= (N/m) to compute the tip position z_tip = z_height - F/k")
        tip = np.asarray(dataset[column], dtype=np.float64)[mask] - force / k
    bad = ~(np.isfinite(force) & np.isfinite(tip))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"non-finite force or position at row {i} of the {segment} segment")
    return -tip, force


def fit_afm(
    dataset: Any,
    *,
    radius: float,
    segment: str = "approach",
    spring_constant: Optional[float] = None,
    height: Optional[str] = None,
    **fit_options: Any,
) -> FitForce:
    """:func:`elastocap.fit_force` of one segment of an afmformats force–distance dataset
    (:func:`indentation_and_force`); ``fit_options`` are ``fit_force``'s keywords
    (``surface_tension``, ``work_of_adhesion``, ...). The fitted contact point is ``−z_c``, minus
    the tip position at contact."""
    ind, force = indentation_and_force(
        dataset, segment, spring_constant=spring_constant, height=height)
    return fit_force(ind, force, radius=radius, segment=segment, **fit_options)
