"""Tests of `elastocap.force_curve` against the CLI's `force-curve --json` (the same numbers bit
for bit, as NumPy arrays) and its error messages."""

import math
import warnings

import numpy as np
import pytest

import elastocap

GEL = dict(radius=1e-3, shear_modulus=1e3, surface_tension=0.03, work_of_adhesion=1e-3)

FLAGS = {
    "radius": "--radius",
    "shear_modulus": "--shear-modulus",
    "youngs_modulus": "--youngs-modulus",
    "surface_tension": "--surface-tension",
    "work_of_adhesion": "--work-of-adhesion",
    "indentation_min": "--indentation-min",
    "indentation_max": "--indentation-max",
    "points": "--points",
    "reference_length": "--reference-length",
}


def argv(geometry, **kw):
    out = ["force-curve", "--geometry", geometry]
    for k, v in kw.items():
        out += [FLAGS[k], str(v) if isinstance(v, int) else repr(float(v))]
    return out


CURVES = [
    ("sphere", dict(GEL, indentation_min=-2e-5, indentation_max=4e-5, points=9)),
    ("sphere", dict(radius=1e-3, youngs_modulus=3e3, surface_tension=1e-4, work_of_adhesion=0.0,
                    indentation_min=1e-6, indentation_max=1e-5, points=5)),
    ("cylinder", dict(radius=2e-3, shear_modulus=1e4, surface_tension=0.04,
                      work_of_adhesion=2e-3, reference_length=0.05, indentation_min=-2e-6,
                      indentation_max=2e-5, points=6)),
]


@pytest.mark.parametrize("geometry, kw", CURVES)
def test_force_curve_matches_cli_json(cli, geometry, kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", elastocap.ElastocapWarning)
        c = elastocap.force_curve(geometry, **kw)
    ref = cli.json(*argv(geometry, **kw))
    assert ref.pop("version") == elastocap.__version__
    assert ref.pop("plot") is None
    assert c.as_dict() == ref
    assert isinstance(c, elastocap.ForceCurve)
    assert isinstance(c.force, np.ndarray) and c.force.dtype == np.float64
    assert c.stable_load_control.dtype == bool and c.segment.dtype == np.int64
    assert len(c.force) == len(ref["points"]) > 0
    for i, p in enumerate(ref["points"]):
        assert c.force[i] == p["force"] and c.indentation[i] == p["indentation"]
        assert bool(c.stable_displacement_control[i]) == p["stable_displacement_control"]
    assert np.all(c.force_error > 0) and np.all(np.isfinite(c.force_error))
    if kw["work_of_adhesion"] > 0:
        assert set(c.marks) >= {"pull_off_load", "jump_in_load"}
    else:
        assert c.marks == {} and c.omega is None


def test_threads_give_the_same_curve():
    kw = dict(GEL, indentation_min=-2e-5, indentation_max=4e-5, points=9)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", elastocap.ElastocapWarning)
        one = elastocap.force_curve("sphere", **kw).as_dict()
        assert elastocap.force_curve("sphere", threads=3, **kw).as_dict() == one
        for bad in (0, 257):
            with pytest.raises(ValueError) as e:
                elastocap.force_curve("sphere", threads=bad, **kw)
            assert str(e.value) == (
                f"invalid threads (worker threads) = {bad}: must be an integer in [1, 256]")


def test_hertz_without_surface_tension_effects():
    # W = 0 and gamma/mu tiny: Hertz, f = (16/3) mu R^(1/2) delta^(3/2), to O(S) ~ 1e-6
    c = elastocap.force_curve("sphere", radius=1e-3, shear_modulus=1e3, surface_tension=6e-8,
                              work_of_adhesion=0.0, indentation_min=1e-7, indentation_max=9e-7,
                              points=5)
    hertz = 16 / 3 * 1e3 * math.sqrt(1e-3) * c.indentation ** 1.5
    assert np.all(np.abs(c.force / hertz - 1) < 0.31 * c.S + 1e-9)


@pytest.mark.parametrize(
    "kw, needle",
    [
        (dict(indentation_min=1e-5, indentation_max=1e-6),
         "delta_max (largest indentation, m) = 1e-6: must be finite and above delta_min"),
        (dict(indentation_min=float("nan"), indentation_max=1e-6), "delta_min"),
        (dict(indentation_min=0.0, indentation_max=1e-6, points=1), "points (number of indentations)"),
        (dict(indentation_min=0.0, indentation_max=1e-6, radius=-1.0), "R (indenter radius, m)"),
    ],
)
def test_bad_input_names_the_parameter(kw, needle):
    args = dict(GEL, points=5)
    args.update(kw)
    with pytest.raises(ValueError, match=None) as e:
        elastocap.force_curve("sphere", **args)
    assert needle in str(e.value)
