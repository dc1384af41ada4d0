"""The path from an afmformats force-distance dataset to `elastocap.fit_force` (`elastocap.afm`):
the shipped synthetic curve turned into an in-memory `AFMForceDistance` (heights and forces as an
instrument records them, a spring constant in the metadata), converted back exactly, and fitted
to the same result as `fit_force` on the converted arrays, with the true parameters recovered."""

import csv
from pathlib import Path

import numpy as np
import pytest

import elastocap
from elastocap import afm

# afmformats is a test dependency (installed by .ci/python.sh): without it these tests fail
from afmformats.mod_force_distance import AFMForceDistance

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "force-curve-gel.csv"
K = 0.05  # N/m, the cantilever of the synthetic instrument
Z_CONTACT = 3.2e-6  # m, the tip's position at the example's indentation origin


def example():
    rows = [r for r in csv.reader(l for l in EXAMPLE.open() if not l.startswith("#"))][1:]
    ind = np.array([float(r[0]) * 1e-9 for r in rows])
    force = np.array([float(r[1]) * 1e-9 for r in rows])
    retract = np.array([r[2] == "retract" for r in rows])
    return ind, force, retract


def dataset(with_tip=False, metadata_k=True):
    ind, force, retract = example()
    # the example's indentation is measured from an origin 150 nm before contact (its
    # contact point); the tip at z_tip = Z - ind, the base at z_tip + F/k
    tip = Z_CONTACT - ind
    data = {"force": force, "height (measured)": tip + force / K, "segment": retract}
    if with_tip:
        data["tip position"] = tip
    meta = {"path": "synthetic-gel.txt", "enum": 0}
    if metadata_k:
        meta["spring constant"] = K
    return AFMForceDistance(data, meta), ind, force, retract


@pytest.mark.parametrize("seg", ["approach", "retract"])
@pytest.mark.parametrize("with_tip", [False, True])
def test_conversion_recovers_the_indentation(seg, with_tip):
    ds, ind, force, retract = dataset(with_tip=with_tip)
    got_ind, got_force = afm.indentation_and_force(ds, seg)
    mask = retract == (seg == "retract")
    assert np.array_equal(got_force, force[mask])
    # -z_tip = ind - Z: the same indentation up to the constant origin, to rounding of F/k
    assert np.allclose(got_ind, ind[mask] - Z_CONTACT, rtol=0, atol=1e-18)


def test_fit_afm_is_fit_force_of_the_converted_curve():
    ds, *_ = dataset()
    ind, force = afm.indentation_and_force(ds, "retract")
    a = afm.fit_afm(ds, radius=1e-5, segment="retract")
    b = elastocap.fit_force(ind, force, radius=1e-5, segment="retract")
    assert a.as_dict() == b.as_dict()
    e = a.elastocapillary
    # the example's truth (its header): mu = 1e4 Pa, gamma = 0.04 N/m, W = 2e-3 J/m^2, and the
    # contact point -z_c = 150 nm - Z in the tip's coordinate
    assert abs(e.shear_modulus - 1e4) < 3 * e.shear_modulus_error
    assert abs(e.surface_tension - 0.04) < 3 * e.surface_tension_error
    assert abs(e.work_of_adhesion - 2e-3) < 3 * e.work_of_adhesion_error
    assert abs(e.contact_point - (150e-9 - Z_CONTACT)) < 3 * e.contact_point_error


def test_approach_fit_with_fixed_adhesion():
    ds, *_ = dataset()
    r = afm.fit_afm(ds, radius=1e-5, segment="approach", work_of_adhesion=0.0)
    e = r.elastocapillary
    assert abs(e.shear_modulus - 1e4) < 3 * e.shear_modulus_error
    assert e.work_of_adhesion_fixed


def test_errors_name_what_is_missing():
    ds, *_ = dataset(metadata_k=False)
    with pytest.raises(ValueError, match="spring constant"):
        afm.indentation_and_force(ds, "approach")
    # with k given it works
    ind, _ = afm.indentation_and_force(ds, "approach", spring_constant=K)
    assert ind.size > 0
    with pytest.raises(ValueError, match="spring_constant"):
        afm.indentation_and_force(ds, "approach", spring_constant=-1.0)
    with pytest.raises(ValueError, match="invalid segment 'sideways'"):
        afm.indentation_and_force(ds, "sideways", spring_constant=K)
    with pytest.raises(ValueError, match="no 'force' column"):
        afm.indentation_and_force({"segment": np.array([False])}, "approach")
    only_approach = {"force": np.array([0.0, 1e-9]), "tip position": np.array([1e-6, 0.9e-6]),
                     "segment": np.array([False, False])}
    with pytest.raises(ValueError, match="no retract segment"):
        afm.indentation_and_force(only_approach, "retract")
    nan = dict(only_approach, force=np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match="row 1"):
        afm.indentation_and_force(nan, "approach")
    no_height = {"force": np.array([0.0]), "segment": np.array([False])}
    with pytest.raises(ValueError, match="tip position"):
        afm.indentation_and_force(no_height, "approach", spring_constant=K)


def test_module_example():
    import doctest
    assert doctest.testmod(afm).failed == 0
