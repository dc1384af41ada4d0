"""Tests of `elastocap.contact`, `elastocap.pulloff` and `elastocap.fit` (SI units) against the
CLI's `contact --json`, `pulloff --json` and `fit --json`: the same numbers bit for bit, and
the same error messages."""

import math
import re
import warnings

import numpy as np
import pytest

import elastocap

# a soft gel on a millimetre sphere: small slopes (W/γ = 1/30), crossover regime
GEL = dict(radius=1e-3, shear_modulus=1e3, surface_tension=0.03, work_of_adhesion=1e-3)
# a stiffer solid on a cylinder (JKR-like)
STIFF = dict(radius=2e-3, shear_modulus=1e7, surface_tension=0.04, work_of_adhesion=2e-3)

FLAGS = {
    "radius": "--radius",
    "shear_modulus": "--shear-modulus",
    "youngs_modulus": "--youngs-modulus",
    "poisson": "--poisson",
    "surface_tension": "--surface-tension",
    "work_of_adhesion": "--work-of-adhesion",
    "load": "--load",
    "contact_size": "--contact-size",
    "reference_length": "--reference-length",
    "control": "--control",
    "step": "--step",
}


def argv(command, geometry, **kw):
    out = [command, "--geometry", geometry]
    for k, v in kw.items():
        out += [FLAGS[k], v if isinstance(v, str) else repr(float(v))]
    return out


def cli_doc(cli, command, geometry, **kw):
    doc = cli.json(*argv(command, geometry, **kw))
    assert doc.pop("version") == elastocap.__version__
    return doc


def quiet(fn, *a, **k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", elastocap.ElastocapWarning)
        return fn(*a, **k)


CONTACTS = [
    ("sphere", dict(GEL, load=0.0)),
    ("sphere", dict(GEL, load=2e-5)),
    ("sphere", dict(GEL, contact_size=2e-4)),
    ("sphere", dict(radius=1e-3, youngs_modulus=3e3, poisson=0.4, surface_tension=0.03,
                    work_of_adhesion=1e-3, load=1e-5)),
    ("cylinder", dict(STIFF, load=0.0)),
    ("cylinder", dict(STIFF, load=0.5, reference_length=0.05)),
    ("cylinder", dict(STIFF, contact_size=1e-4, step=0.25)),
]


@pytest.mark.parametrize("geometry, kw", CONTACTS)
def test_contact_matches_cli_json(cli, geometry, kw):
    c = quiet(elastocap.contact, geometry, **kw)
    ref = cli_doc(cli, "contact", geometry, **kw)
    assert c.as_dict() == ref
    assert isinstance(c, elastocap.Contact) and isinstance(c.branches[0], elastocap.Branch)
    assert c.geometry == geometry and type(c.load) is float and type(c.unknowns) is int
    if "contact_size" in kw:
        assert c.given == "contact_size" and c.contact_size == kw["contact_size"]
    else:
        assert c.given == "load"


def test_contact_with_several_branches(cli):
    # a tensile load between the pull-off force and zero: a stable and an unstable contact
    p = elastocap.pulloff("sphere", **GEL)
    load = 0.5 * p.pull_off_force
    c = elastocap.contact("sphere", **GEL, load=load)
    assert c.multiple_solutions and len(c.branches) >= 2
    assert {b.branch for b in c.branches} == {"stable", "unstable"}
    assert c.branch == "stable" and c.contact_size == max(b.contact_size for b in c.branches)
    for b in c.branches:
        assert abs(b.load - load) <= 1e-9 * abs(load)
    assert c.as_dict() == cli_doc(cli, "contact", "sphere", **GEL, load=load)


PULLOFFS = [
    ("sphere", dict(GEL)),
    ("sphere", dict(GEL, control="displacement")),
    ("sphere", dict(radius=1e-3, shear_modulus=1e6, surface_tension=0.02, work_of_adhesion=1e-3)),
    ("cylinder", dict(STIFF)),
    ("cylinder", dict(STIFF, control="displacement", reference_length=0.1)),
]


@pytest.mark.parametrize("geometry, kw", PULLOFFS)
def test_pulloff_matches_cli_json(cli, geometry, kw):
    p = quiet(elastocap.pulloff, geometry, **kw)
    ref = cli_doc(cli, "pulloff", geometry, **kw)
    assert p.as_dict() == ref
    assert p.control == kw.get("control", "load")
    assert p.pull_off_force < 0 and p.pull_off_force_error < 1e-6 * abs(p.pull_off_force)
    if p.indentation_at_pull_off is not None:
        assert 0 < p.indentation_at_pull_off_error < 1e-6 * abs(p.indentation_at_pull_off)


def test_pulloff_approaches_jkr_for_a_stiff_solid():
    p = elastocap.pulloff("sphere", radius=1e-3, shear_modulus=1e9, surface_tension=0.02,
                          work_of_adhesion=1e-3)
    assert p.omega < 1e-3
    assert p.ratio_to_jkr == pytest.approx(-1.0, abs=0.02)
    assert p.jkr_pull_off_force == pytest.approx(-1.5 * math.pi * 1e-3 * 1e-3, rel=1e-15)


def synthetic(geometry, material, sizes, with_indentation=False, noise=0.0):
    rng = np.random.default_rng(7)
    cs = [elastocap.contact(geometry, **material, contact_size=float(l)) for l in sizes]
    load = np.array([c.load for c in cs])
    load = load + noise * np.abs(load).max() * rng.standard_normal(len(load))
    ind = np.array([c.indentation for c in cs]) if with_indentation else None
    return load, ind


def write_csv(path, sizes, load, ind=None):
    lines = ["# synthetic data", "contact_size,load" + (",indentation" if ind is not None else "")]
    for i, l in enumerate(sizes):
        row = [repr(float(l)), repr(float(load[i]))]
        if ind is not None:
            row.append(repr(float(ind[i])))
        lines.append(",".join(row))
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("gamma_fixed, with_indentation", [(False, False), (True, False),
                                                           (False, True)])
def test_fit_matches_cli_json_and_recovers_the_material(cli, tmp_path, gamma_fixed,
                                                        with_indentation):
    sizes = np.geomspace(1e-4, 6e-4, 9)
    load, ind = synthetic("sphere", GEL, sizes, with_indentation, noise=1e-3)
    path = tmp_path / "data.csv"
    write_csv(path, sizes, load, ind)
    kw = dict(radius=GEL["radius"])
    extra = ["--radius", repr(GEL["radius"])]
    if gamma_fixed:
        kw["surface_tension"] = GEL["surface_tension"]
        extra += ["--surface-tension", repr(GEL["surface_tension"])]
    f = quiet(elastocap.fit, "sphere", load, sizes, ind, **kw)
    ref = cli.json("fit", path, "--geometry", "sphere", *extra)
    assert ref.pop("version") == elastocap.__version__ and ref.pop("plot") is None
    d = f.as_dict()
    model = {k: d.pop(k) for k in ["model_load", "model_indentation"]}
    assert d == ref
    assert f.surface_tension_fixed == gamma_fixed
    assert (f.surface_tension_error is None) == gamma_fixed
    assert f.load_residuals.shape == (9,) and f.correlation.shape == (len(f.parameters),) * 2
    assert np.allclose(np.array(model["model_load"]) - load, f.load_residuals, rtol=0, atol=1e-18)
    assert f.shear_modulus == pytest.approx(GEL["shear_modulus"], rel=0.05)
    assert f.work_of_adhesion == pytest.approx(GEL["work_of_adhesion"], rel=0.2)
    # the model curve is the CLI's --curve-out
    out = tmp_path / "curve.csv"
    cli.ok("fit", path, "--geometry", "sphere", *extra, "--curve-out", out)
    from conftest import read_csv

    curve = read_csv(out.read_text())
    ls = np.array([float(v) for v in curve["contact_size"]])
    fl, fd = f.curve(ls)
    assert np.array_equal(fl, [float(v) for v in curve["load"]])
    if with_indentation:
        assert np.array_equal(fd, [float(v) for v in curve["indentation"]])
    else:
        assert fd is None


def test_physical_results_are_deterministic():
    a = elastocap.pulloff("cylinder", **STIFF)
    b = elastocap.pulloff("cylinder", **STIFF)
    assert a == b


# ------------------------------------------------------------------------------------------
# bad input
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "key, value, name",
    [
        ("radius", -1.0, "R (indenter radius, m)"),
        ("radius", float("nan"), "R (indenter radius, m)"),
        ("shear_modulus", 0.0, "mu (shear modulus, Pa)"),
        ("surface_tension", float("inf"), "gamma (surface tension, N/m)"),
        ("work_of_adhesion", -1e-3, "W (work of adhesion, J/m^2)"),
    ],
)
def test_bad_material_raises_the_library_message(cli, key, value, name):
    kw = dict(GEL, load=0.0)
    kw[key] = value
    with pytest.raises(ValueError) as info:
        elastocap.contact("sphere", **kw)
    shown = {"nan": "NaN"}.get(repr(value), np.format_float_positional(value, trim="-")
                               if math.isfinite(value) else repr(value))
    assert str(info.value) == f"invalid {name} = {shown}: must be finite and > 0"
    line = cli.error(*argv("contact", "sphere", **kw))
    assert f"'{FLAGS[key]} " in line and line.endswith("must be finite and > 0")
    with pytest.raises(ValueError, match=re.escape(str(info.value))):
        elastocap.pulloff("sphere", **{k: v for k, v in kw.items() if k != "load"})


def test_library_errors_equal_the_cli_stderr(cli):
    cases = [
        ("contact", "sphere", dict(GEL, work_of_adhesion=0.1, load=0.0)),  # W > 2γ
        ("contact", "sphere", dict(GEL, load=-1.0)),  # below the pull-off force
        ("contact", "sphere", dict(GEL, contact_size=1e3)),  # outside the solver's range
        ("contact", "sphere", dict(GEL, load=0.0, reference_length=1.0)),  # L for the sphere
        ("contact", "sphere", dict(radius=1e-3, youngs_modulus=3e3, poisson=0.7,
                                   surface_tension=0.03, work_of_adhesion=1e-3, load=0.0)),
        ("pulloff", "cylinder", dict(STIFF, control="displacement")),  # needs L
    ]
    for command, geometry, kw in cases:
        fn = getattr(elastocap, command)
        with pytest.raises(ValueError) as info:
            quiet(fn, geometry, **kw)
        line = cli.error(*argv(command, geometry, **kw))
        assert line == f"error: {info.value}", (command, kw)


def test_exactly_one_of_the_alternatives(cli):
    mat = dict(radius=1e-3, surface_tension=0.03, work_of_adhesion=1e-3)
    for kw in [dict(shear_modulus=1e3, youngs_modulus=3e3), dict()]:
        with pytest.raises(ValueError) as info:
            elastocap.contact("sphere", **mat, **kw, load=0.0)
        msg = str(info.value)
        assert "mu (shear modulus, Pa)" in msg and "E (Young's modulus, Pa)" in msg
        assert cli.error(*argv("contact", "sphere", **mat, **kw, load=0.0)).startswith("error: ")
    for kw in [dict(load=0.0, contact_size=1e-4), dict()]:
        with pytest.raises(ValueError) as info:
            elastocap.contact("sphere", **GEL, **kw)
        msg = str(info.value)
        assert "P (load)" in msg and "l (contact size, m)" in msg
        line = cli.error(*argv("contact", "sphere", **GEL, **kw))
        assert "--load <P>" in line and "--contact-size <L>" in line
    # a Poisson ratio means nothing with the shear modulus (the CLI's `--poisson` "requires"
    # `--youngs-modulus`, though its parser lets it pass and ignores it)
    with pytest.raises(ValueError, match=r"nu \(Poisson ratio\)"):
        elastocap.contact("sphere", **GEL, poisson=0.3, load=0.0)


def test_bad_choices_and_fit_data():
    with pytest.raises(ValueError, match='invalid geometry "cone"'):
        elastocap.contact("cone", **GEL, load=0.0)
    with pytest.raises(ValueError, match='invalid control "force"'):
        elastocap.pulloff("sphere", **GEL, control="force")
    with pytest.raises(ValueError) as info:
        elastocap.fit("sphere", [1e-5, 2e-5], [1e-4, 2e-4], radius=1e-3)
    assert str(info.value).startswith("invalid N (number of data points) = 2: must be at least 4")
    with pytest.raises(ValueError, match=re.escape("invalid contact_size (data, m) = -0.0001")):
        elastocap.fit("sphere", [1e-5] * 4, [1e-4, -1e-4, 2e-4, 3e-4], radius=1e-3)
    with pytest.raises(ValueError, match="as many values as the load column"):
        elastocap.fit("sphere", [1e-5] * 4, [1e-4] * 5, radius=1e-3)
    with pytest.raises(ValueError, match="must be a 1-D array"):
        elastocap.fit("sphere", [[1e-5] * 4], [1e-4] * 4, radius=1e-3)


def write_weighted_csv(path, sizes, load, columns):
    """CSV with `contact_size, load` and the error columns `columns` (name → values)."""
    names = list(columns)
    lines = [",".join(["contact_size", "load", *names])]
    for i, l in enumerate(sizes):
        row = [repr(float(l)), repr(float(load[i]))] + [repr(float(columns[n][i])) for n in names]
        lines.append(",".join(row))
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("case", ["error_bars", "contact_size_error", "relative", "hc3"])
def test_weighted_fit_matches_cli_json(cli, tmp_path, case):
    sizes = np.geomspace(1e-4, 6e-4, 12)
    load, _ = quiet(synthetic, "sphere", GEL, sizes)
    rng = np.random.default_rng(3)
    sigma = 0.01 * np.abs(load)
    load = load + sigma * rng.standard_normal(len(load))
    path = tmp_path / "data.csv"
    kw = dict(radius=GEL["radius"], surface_tension=GEL["surface_tension"])
    extra = ["--radius", repr(GEL["radius"]), "--surface-tension", repr(GEL["surface_tension"])]
    if case == "error_bars":
        write_weighted_csv(path, sizes, load, {"load_error": sigma})
        kw["load_error"] = sigma
    elif case == "contact_size_error":
        cs = 1e-3 * sizes
        write_weighted_csv(path, sizes, load, {"load_error": sigma, "contact_size_error": cs})
        kw.update(load_error=sigma, contact_size_error=cs)
    else:
        write_csv(path, sizes, load)
        kw["scatter"] = "relative"
        extra += ["--scatter", "relative"]
        if case == "hc3":
            kw["covariance"] = "hc3"
            extra += ["--covariance", "hc3"]
    f = quiet(elastocap.fit, "sphere", load, sizes, **kw)
    ref = cli.json("fit", path, "--geometry", "sphere", *extra)
    assert ref.pop("version") == elastocap.__version__ and ref.pop("plot") is None
    d = f.as_dict()
    for k in ["model_load", "model_indentation"]:
        d.pop(k)
    assert d == ref
    assert f.scatter == ("relative" if case in ("relative", "hc3") else "error_bars")
    assert f.covariance == {"hc3": "hc3", "relative": "classical"}.get(case, "error_bars")
    assert isinstance(f.load_sigma, np.ndarray) and f.load_sigma.shape == (12,)
    if f.scatter == "error_bars":
        assert f.chi2_per_dof == pytest.approx(f.chi2 / f.dof) and 0 < f.chi2_p_value < 1
        assert f.error_columns[0] == "load_error"
    else:
        assert f.chi2 is None and 0.003 < f.load_scatter < 0.03
    assert f.shear_modulus == pytest.approx(GEL["shear_modulus"], rel=0.05)


def test_bad_error_bars_and_scatter():
    sizes = np.geomspace(1e-4, 6e-4, 6)
    load, _ = quiet(synthetic, "sphere", GEL, sizes)
    sigma = 0.01 * np.abs(load)
    kw = dict(radius=1e-3, surface_tension=0.03)
    bad = sigma.copy()
    bad[1] = 0.0
    with pytest.raises(ValueError) as info:
        elastocap.fit("sphere", load, sizes, load_error=bad, **kw)
    assert str(info.value).startswith(
        "invalid load_error (data) = 0: must be finite and > 0 (data point 2")
    bad[1] = float("nan")
    with pytest.raises(ValueError, match=re.escape("load_error (data) = NaN: must be finite and > 0")):
        elastocap.fit("sphere", load, sizes, load_error=bad, **kw)
    with pytest.raises(ValueError, match="as many values as the load column"):
        elastocap.fit("sphere", load, sizes, load_error=sigma[:5], **kw)
    with pytest.raises(ValueError, match="must be a 1-D array"):
        elastocap.fit("sphere", load, sizes, load_error=[sigma], **kw)
    with pytest.raises(ValueError, match=re.escape("contact_size_error (data, m) = -1e-6")):
        elastocap.fit("sphere", load, sizes, load_error=sigma,
                      contact_size_error=[-1e-6] * 6, **kw)
    with pytest.raises(ValueError, match="load_error is missing"):
        elastocap.fit("sphere", load, sizes, contact_size_error=[1e-6] * 6, **kw)
    with pytest.raises(ValueError, match="scatter relative and error bars .load_error. were both"):
        elastocap.fit("sphere", load, sizes, load_error=sigma, scatter="relative", **kw)
    with pytest.raises(ValueError, match='invalid scatter "poisson": must be "absolute" or "relative"'):
        elastocap.fit("sphere", load, sizes, scatter="poisson", **kw)
    with pytest.raises(ValueError, match="invalid covariance 'bootstrap': must be one of"):
        elastocap.fit("sphere", load, sizes, covariance="bootstrap", **kw)
    with pytest.raises(ValueError, match="covariance error_bars needs error bars"):
        elastocap.fit("sphere", load, sizes, covariance="error_bars", **kw)


def test_small_slope_warning_is_a_python_warning(cli):
    wet = dict(GEL, work_of_adhesion=0.02)  # (W/γ)^(1/2) = 0.82
    with pytest.warns(elastocap.ElastocapWarning, match="is not small") as record:
        c = elastocap.contact("sphere", **wet, load=0.0)
    assert c.small_slope_warning == str(record[0].message)
    r = cli.run(*argv("contact", "sphere", **wet, load=0.0), "--json")
    assert r.returncode == 0 and f"warning: {c.small_slope_warning}" in r.stderr
    with pytest.warns(elastocap.ElastocapWarning):
        elastocap.pulloff("sphere", **wet)


def test_contact_size_warning_is_a_python_warning(cli):
    # l = 1 m on R = 1 mm: l/R = 1000 is not small; both validity numbers are in the results
    big = GEL["radius"] * 1000
    with pytest.warns(elastocap.ElastocapWarning, match="l/R = 1000 is not small"):
        c = elastocap.contact("sphere", **GEL, contact_size=big)
    assert c.contact_size_ratio == pytest.approx(1000.0, rel=1e-15)
    assert any("l/R" in w for w in c.validity_warnings)
    r = cli.run(*argv("contact", "sphere", **GEL, contact_size=big), "--json")
    assert r.returncode == 0 and "warning: l/R = 1000 is not small" in r.stderr
    p = quiet(elastocap.pulloff, "sphere", **GEL)
    assert p.contact_size_ratio == p.contact_size_at_pull_off / GEL["radius"]
    assert p.slope_parameter == pytest.approx((GEL["work_of_adhesion"] / GEL["surface_tension"]) ** 0.5)


# ------------------------------------------------------------------------------------------
# on an elastic layer (docs/layers.md)
# ------------------------------------------------------------------------------------------

GEL = dict(radius=1e-3, shear_modulus=1e3, surface_tension=0.02, work_of_adhesion=0.001)
GEL_FLAGS = ["--radius", "1e-3", "--shear-modulus", "1e3", "--surface-tension", "0.02",
             "--work-of-adhesion", "0.001"]


def test_contact_and_pulloff_on_a_layer_match_the_cli(cli):
    c = elastocap.contact("cylinder", **GEL, load=0.0, thickness=5e-5, base="sliding")
    ref = cli.json("contact", "--geometry", "cylinder", *GEL_FLAGS, "--load", "0",
                   "--thickness", "5e-5", "--base", "sliding")
    assert c.substrate == ref["substrate"] == {
        "kind": "layer", "thickness": 5e-5, "base": "sliding", "poisson": 0.5}
    assert c.contact_size == ref["contact_size"]
    assert c.load == ref["load"]
    half = elastocap.contact("cylinder", **GEL, load=0.0)
    assert half.substrate == {"kind": "half-space"}
    assert c.contact_size < half.contact_size
    p = elastocap.pulloff("cylinder", **GEL, thickness=5e-5, control="displacement")
    ref = cli.json("pulloff", "--geometry", "cylinder", *GEL_FLAGS, "--thickness", "5e-5",
                   "--control", "displacement")
    assert p.pull_off_force == ref["pull_off_force"]
    assert p.substrate["kind"] == "layer"


def test_bad_layer_keywords_in_si():
    with pytest.raises(ValueError, match="give its thickness"):
        elastocap.contact("cylinder", **GEL, load=0.0, base="sliding")
    with pytest.raises(ValueError, match=r"invalid t \(layer thickness, m\)"):
        elastocap.contact("cylinder", **GEL, load=0.0, thickness=-1.0)
    with pytest.raises(ValueError, match=r"invalid t \(layer thickness, m\)"):
        elastocap.contact("sphere", **GEL, load=0.0, thickness=-1.0)


def test_sphere_contact_on_a_layer_matches_the_cli(cli):
    c = elastocap.contact("sphere", **GEL, load=0.0, thickness=5e-5)
    ref = cli.json("contact", "--geometry", "sphere", *GEL_FLAGS, "--load", "0",
                   "--thickness", "5e-5")
    assert c.substrate == ref["substrate"]
    assert c.contact_size == ref["contact_size"]
    assert c.contact_size < elastocap.contact("sphere", **GEL, load=0.0).contact_size


def test_fit_on_a_layer_matches_the_cli(cli, tmp_path):
    """fit(..., thickness=, base=) is the CLI's ``fit --thickness --base``: noise-free loads of
    the direct contact on a 100 µm sliding film recover the material; ``substrate`` names the
    layer; the model curve is the layer's (the CLI's --curve-out)."""
    mat = dict(radius=1e-3, shear_modulus=1e3, surface_tension=0.03, work_of_adhesion=1e-3)
    sizes = np.geomspace(35e-6, 300e-6, 8)
    load = np.array([
        quiet(elastocap.contact, "cylinder", **mat, contact_size=float(l), thickness=1e-4,
              base="sliding").load
        for l in sizes
    ])
    path = tmp_path / "layer.csv"
    write_csv(path, sizes, load, None)
    f = quiet(elastocap.fit, "cylinder", load, sizes, radius=1e-3, thickness=1e-4,
              base="sliding")
    ref = cli.json("fit", path, "--geometry", "cylinder", "--radius", "1e-3", "--thickness",
                   "1e-4", "--base", "sliding")
    assert ref.pop("version") == elastocap.__version__ and ref.pop("plot") is None
    d = f.as_dict()
    for k in ["model_load", "model_indentation"]:
        d.pop(k)
    assert d == ref
    assert f.substrate == {"kind": "layer", "thickness": 1e-4, "base": "sliding", "poisson": 0.5}
    assert f.shear_modulus == pytest.approx(1e3, rel=1e-9)
    assert f.work_of_adhesion == pytest.approx(1e-3, rel=1e-9)
    assert f.surface_tension == pytest.approx(0.03, rel=1e-9)
    out = tmp_path / "curve.csv"
    cli.ok("fit", path, "--geometry", "cylinder", "--radius", "1e-3", "--thickness", "1e-4",
           "--base", "sliding", "--curve-out", out)
    from conftest import read_csv

    curve = read_csv(out.read_text())
    ls = np.array([float(v) for v in curve["contact_size"]])
    fl, _ = f.curve(ls)
    assert np.array_equal(fl, [float(v) for v in curve["load"]])
    half = quiet(elastocap.fit, "cylinder", load, sizes, radius=1e-3, surface_tension=0.03)
    assert half.substrate == {"kind": "half-space"}
    with pytest.raises(ValueError, match="give its thickness"):
        elastocap.fit("cylinder", load, sizes, radius=1e-3, base="sliding")
    with pytest.raises(ValueError, match="give its thickness"):
        elastocap.fit("cylinder", load, sizes, radius=1e-3, poisson=0.3)
    with pytest.raises(ValueError, match="data point 1"):
        elastocap.fit("cylinder", load, sizes, radius=1e-3, thickness=1e-7)
