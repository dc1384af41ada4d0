"""Tests of `elastocap.fit_force` against the CLI's `fit-force --json` on the shipped example
(the same numbers bit for bit, NumPy arrays), the recovery of the example's true parameters, and
its error messages."""

import csv
import warnings
from pathlib import Path

import numpy as np
import pytest

import elastocap

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "force-curve-gel.csv"


def segment(name):
    rows = [r for r in csv.reader(l for l in EXAMPLE.open() if not l.startswith("#"))][1:]
    rows = [r for r in rows if r[2] == name]
    return (np.array([float(r[0]) * 1e-9 for r in rows]),
            np.array([float(r[1]) * 1e-9 for r in rows]))


UNITS = ["--geometry", "sphere", "--radius", "1e-05", "--columns", "indentation_nm,force_nN",
         "--indentation-unit", "nm", "--force-unit", "nN"]


@pytest.mark.parametrize("seg, fixed, flags", [
    ("retract", {}, []),
    ("approach", {"work_of_adhesion": 0.0}, ["--work-of-adhesion", "0"]),
])
def test_fit_force_matches_cli_json(cli, seg, fixed, flags):
    ind, force = segment(seg)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", elastocap.ElastocapWarning)
        r = elastocap.fit_force(ind, force, radius=1e-5, segment=seg, **fixed)
    ref = cli.json("fit-force", str(EXAMPLE), *UNITS, "--segment", seg, *flags)
    assert ref.pop("version") == elastocap.__version__
    assert ref.pop("plot") is None
    assert r.as_dict() == ref
    assert isinstance(r, elastocap.FitForce)
    assert isinstance(r.elastocapillary, elastocap.ForceFit)
    assert r.elastocapillary.residuals.dtype == np.float64
    assert r.elastocapillary.correlation.shape == (len(r.elastocapillary.parameters),) * 2
    # the warnings the CLI prints, as ElastocapWarning
    assert [str(w.message) for w in caught] == [
        f"{m} fit: {w}" for m in ("elastocapillary", "hertz", "jkr")
        if ref[m] is not None for w in ref[m]["warnings"]]
    e = r.elastocapillary
    assert abs(e.shear_modulus - 1e4) < 3 * e.shear_modulus_error
    assert abs(e.surface_tension - 0.04) < 3 * e.surface_tension_error
    assert abs(e.contact_point - 150e-9) < 3 * e.contact_point_error
    assert r.shear_modulus_bias["hertz"] == r.hertz.shear_modulus / e.shear_modulus - 1
    if seg == "approach":
        assert r.jkr is None and e.work_of_adhesion_fixed and e.work_of_adhesion_error is None


@pytest.mark.parametrize("kw, needle", [
    (dict(radius=-1e-5), "R (indenter radius, m)"),
    (dict(radius=1e-5, segment="sideways"), "invalid segment \"sideways\""),
    (dict(radius=1e-5, geometry="cylinder"), "sphere only"),
    (dict(radius=1e-5, surface_tension=0.0), "gamma (surface tension, N/m)"),
    (dict(radius=1e-5, work_of_adhesion=-1.0), "W (work of adhesion, J/m^2)"),
])
def test_bad_input_names_the_parameter(kw, needle):
    ind, force = segment("approach")
    with pytest.raises(ValueError) as e:
        elastocap.fit_force(ind, force, **kw)
    assert needle in str(e.value)


def test_bad_arrays():
    with pytest.raises(ValueError, match="number of data points"):
        elastocap.fit_force([1e-7], [1e-9], radius=1e-5)
    with pytest.raises(ValueError, match="finite"):
        elastocap.fit_force([0, 1e-7, 2e-7, 3e-7, 4e-7], [0, 1e-9, np.nan, 3e-9, 4e-9],
                            radius=1e-5)
    with pytest.raises(ValueError, match="1-D array"):
        elastocap.fit_force([[0, 1e-7]], [[0, 1e-9]], radius=1e-5)
