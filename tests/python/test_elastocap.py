"""Tests of the Python package `elastocap` against the `elastocap` command line.

The numbers must agree bit for bit with the CLI's JSON and CSV (the same library, the same
floating-point operations; both print shortest round-trip representations), and bad input must
raise ValueError with the library's message: the text the CLI prints after `error: ` for
library errors, and, for its argument-range errors, the same parameter and range as the CLI's
parser names.
"""

import doctest
import math
import os
import re
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import elastocap
from conftest import REPO, read_csv

NAN, INF = float("nan"), float("inf")

# (geometry, S, given, value): cases over the whole range of S, both conditions, signs of F
CASES = [
    ("cylinder", 1e-6, "F", 0.0),
    ("cylinder", 1e-2, "F", 0.0),
    ("cylinder", 0.3, "F", 0.5),
    ("cylinder", 1.0, "A", 1.0),
    ("cylinder", 10.0, "F", -2.5),
    ("cylinder", 1e6, "A", 0.0),
    ("sphere", 1e-3, "F", 0.0),
    ("sphere", 0.5, "A", 2.0),
    ("sphere", 20.0, "F", -1.0),
]

SOLVERS = {"cylinder": elastocap.cylinder, "sphere": elastocap.sphere}


def solve(geometry, S, given, value, **kw):
    return SOLVERS[geometry](S, **{given: value}, **kw)


def cli_args(geometry, S, given, value):
    return [geometry, "-S", repr(S), f"-{given}", repr(value)]


def cell(x: str) -> float:
    return float(x)  # the CSV writes 1.5e0, nan, inf, -inf: all parse


def same(a, b) -> bool:
    """Bitwise-equal floats (NaN equal to NaN)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


# ------------------------------------------------------------------------------------------
# single solves, profiles
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(map(str, c)))
def test_solution_matches_cli_json(cli, case):
    sol = solve(*case)
    ref = cli.json(*cli_args(*case))
    d = sol.as_dict()
    assert set(ref) - set(d) == {"profile", "version"}
    for key, value in d.items():
        assert value == ref[key], key
        assert getattr(sol, key) == value
    assert ref["version"] == elastocap.__version__
    # attributes are plain Python numbers
    for key in ["S", "A", "F", "u_edge", "indentation", "edge_height", "error_estimate",
                "relative_error_estimate", "decay_residual", "step"]:
        assert type(getattr(sol, key)) is float, key
    assert type(sol.unknowns) is int
    assert sol.given == case[2]
    assert getattr(sol, case[2]) == case[3]
    assert sol.u_edge == 1.0 - sol.A


@pytest.mark.parametrize("case", [CASES[1], CASES[4], CASES[7]], ids=lambda c: "-".join(map(str, c)))
@pytest.mark.parametrize("points", [2, 41])
def test_profile_matches_cli_csv(cli, tmp_path, case, points):
    out = tmp_path / "profile.csv"
    cli.ok(*cli_args(*case), "--profile", out, "--points", points)
    ref = read_csv(out.read_text())
    prof = solve(*case).profile(points=points)
    assert len(prof) == points
    cols = prof.as_dict()
    assert list(cols) == list(ref)
    for name, values in ref.items():
        if name == "region":
            assert list(cols[name]) == values
            assert list(prof.region) == values
        else:
            assert cols[name].dtype == np.float64 and cols[name].shape == (points,)
            assert same(cols[name], [cell(v) for v in values]), name
            assert same(getattr(prof, name), cols[name])
    assert same(prof.inside, prof.X < 1)


def test_profile_default_points_is_the_clis(cli, tmp_path):
    out = tmp_path / "p.csv"
    cli.ok("cylinder", "-S", "0.1", "-A", "2", "--profile", out)
    ref = read_csv(out.read_text())
    prof = elastocap.cylinder(0.1, A=2.0).profile()
    assert len(prof) == 401 == len(ref["X"])
    assert same(prof.H, [cell(v) for v in ref["H"]])


@pytest.mark.parametrize("geometry", ["cylinder", "sphere"])
def test_evaluate_agrees_with_profile_and_keeps_shape(geometry):
    sol = SOLVERS[geometry](0.05, F=0.2)
    prof = sol.profile(points=60)
    inside = prof.inside
    at_x = sol.evaluate(prof.X[inside])
    at_gap = sol.evaluate_gap(prof.X_minus_1[~inside])
    for name in ["X", "X_minus_1", "H", "u", "H2", "stress", "H_error", "u_error", "H2_error",
                 "stress_error"]:
        assert same(getattr(at_x, name), getattr(prof, name)[inside]), name
        assert same(getattr(at_gap, name), getattr(prof, name)[~inside]), name
    # shapes: a float gives 0-d arrays, a 2-D array gives 2-D arrays, lists and ints are accepted
    p0 = sol.evaluate(0.5)
    assert p0.H.shape == () and float(p0.H) == float(sol.evaluate([0.5]).H[0])
    grid = np.array([[0.0, 0.25], [2.0, 10.0]])
    p2 = sol.evaluate(grid)
    assert p2.H.shape == (2, 2) and p2.inside.tolist() == [[True, True], [False, False]]
    assert same(p2.u.ravel(), sol.evaluate(grid.ravel().tolist()).u)
    assert same(sol.evaluate([0, 2]).H, sol.evaluate(np.array([0.0, 2.0])).H)
    # inside the contact u = X and H'' = 1; H(X) = X²/2 + H(1) − 1/2
    assert same(p2.u[0], grid[0]) and same(p2.H2[0], [1.0, 1.0])
    assert float(p0.H) == pytest.approx(0.125 + sol.edge_height - 0.5, abs=1e-15)
    # X just outside: evaluate(1 + g) agrees with evaluate_gap(g) to the digits X − 1 keeps
    g = 0.37
    assert float(sol.evaluate(1 + g).H) == pytest.approx(float(sol.evaluate_gap(g).H), rel=1e-13)


def test_sphere_and_cylinder_differ_and_step_is_used(cli):
    c, s = elastocap.cylinder(0.2, F=0.0), elastocap.sphere(0.2, F=0.0)
    assert c.geometry == "cylinder" and s.geometry == "sphere"
    assert (c.step, s.step) == (0.3, 0.2)
    assert c.units["F"] != s.units["F"]
    fine = elastocap.cylinder(0.2, F=0.0, step=0.2)
    assert fine.step == 0.2 and fine.unknowns > c.unknowns
    assert abs(fine.A - c.A) <= c.error_estimate
    ref = cli.json("cylinder", "-S", "0.2", "-F", "0", "--step", "0.2")
    assert fine.as_dict() == {k: v for k, v in ref.items() if k not in ("profile", "version")}


# ------------------------------------------------------------------------------------------
# sweeps
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "geometry, given, value, smin, smax, points",
    [
        ("cylinder", "F", 0.0, 1e-6, 1e6, 25),
        ("cylinder", "A", 1.5, 0.01, 100.0, 7),
        ("sphere", "F", -0.5, 1e-3, 10.0, 6),
        ("cylinder", "F", 0.25, 0.5, 0.5, 1),
    ],
)
def test_sweep_matches_cli_csv(cli, geometry, given, value, smin, smax, points):
    ref = read_csv(cli.ok("sweep", geometry, f"-{given}", repr(value), "--tension-min",
                          repr(smin), "--tension-max", repr(smax), "--points", points))
    sw = elastocap.sweep(geometry, smin, smax, points, **{given: value})
    assert (sw.geometry, sw.given, len(sw)) == (geometry, given, points)
    cols = sw.as_dict()
    assert list(cols) == list(ref)
    for name, values in ref.items():
        arr = getattr(sw, name)
        assert arr.shape == (points,)
        if name == "unknowns":
            assert arr.dtype == np.int64 and arr.tolist() == [int(v) for v in values]
        else:
            assert arr.dtype == np.float64 and same(arr, [cell(v) for v in values]), name
    assert sw.S[0] == smin and sw.S[-1] == smax


def test_sweep_rows_equal_single_solves():
    sw = elastocap.sweep("sphere", 0.01, 1.0, 3, A=1.0)
    for i, S in enumerate(sw.S):
        sol = elastocap.sphere(float(S), A=1.0)
        assert (sw.F[i], sw.error_estimate[i], sw.indentation[i], sw.unknowns[i]) == (
            sol.F, sol.error_estimate, sol.indentation, sol.unknowns)
        assert sw.indentation_error[i] == sol.indentation_error > 0


# ------------------------------------------------------------------------------------------
# similarity
# ------------------------------------------------------------------------------------------


def _similarity_matches(res, ref):
    assert same(res.zeta, ref["zeta"])
    assert same(res.H, ref["H"]) and same(res.H1, ref["H1"])
    assert same(res.H2, [INF if v is None else v for v in ref["H2"]])
    assert res.log_constant == ref["log_constant"]
    assert res.asymptote_coefficient == ref["asymptote_coefficient"]


def test_similarity_default_matches_cli_json(cli):
    res = elastocap.similarity()
    _similarity_matches(res, cli.json("similarity"))
    assert res.zeta.shape == (13,)


def test_similarity_at_points_matches_cli_json(cli):
    zeta = [0.0, 1e-120, 1e-8, 0.3, 1.0, 7.5, 1e5, 1e150]
    ref = cli.json("similarity", "--at", ",".join(map(repr, zeta)))
    res = elastocap.similarity(np.array(zeta))
    _similarity_matches(res, ref)
    assert res.H2[0] == INF and res.H1[0] == -1.0 and res.H[0] == 0.0
    assert np.all(res.H_error >= 0) and np.all(res.H1_error < 1e-13)
    assert res.log_constant == pytest.approx(1 - 0.5772156649015329 - math.log(math.pi), abs=1e-14)
    assert res.asymptote_coefficient == pytest.approx(1.0, abs=1e-14)


def test_similarity_shapes():
    r0 = elastocap.similarity(2.0)
    assert r0.H.shape == r0.H1.shape == r0.H2.shape == r0.zeta.shape == ()
    assert float(r0.H1) == float(elastocap.similarity([2.0]).H1[0])
    r2 = elastocap.similarity(np.linspace(0, 5, 6).reshape(2, 3))
    assert r2.H.shape == (2, 3)
    assert same(r2.H.ravel(), elastocap.similarity(np.linspace(0, 5, 6)).H)
    assert elastocap.similarity([1, 2]).H.dtype == np.float64  # integers are converted
    assert elastocap.similarity([]).H.shape == (0,)
    d = r2.as_dict()
    assert {"zeta", "H", "H1", "H2", "log_constant", "asymptote_coefficient"} <= set(d)


# ------------------------------------------------------------------------------------------
# bad input: ValueError with the library's message, as the CLI's
# ------------------------------------------------------------------------------------------

RANGE_S = "must be finite and in [1e-6, 1e6]"
RANGE_A = "must be finite and in [0, 1e9]"
RANGE_F = "must be finite and in [-1e12, 1e12]"
RANGE_STEP = "must be finite and in [0.05, 0.6]"
NAMES = {"S": "S (surface tension number)", "A": "A (adhesion number)", "F": "F (load)"}
CLI_FLAGS = {"S": "--tension <S>", "A": "--adhesion <A>", "F": "--load <F>"}
RANGES = {"S": RANGE_S, "A": RANGE_A, "F": RANGE_F}


def shown(v: float) -> str:
    """The library's numbers in messages (``elastocap::format::exact``): the shortest round
    trip, plain for 1e-4 <= |v| < 1e6 and whole numbers below 1e15, otherwise with an exponent
    (``5e-7``, ``2.5e9``); NaN, inf, -inf."""
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if v == 0 or 1e-4 <= abs(v) < 1e6 or (float(v).is_integer() and abs(v) < 1e15):
        return np.format_float_positional(v, trim="-")
    mantissa, exponent = np.format_float_scientific(v, trim="-").split("e")
    return f"{mantissa.rstrip('.')}e{int(exponent)}"


# (geometry, S, given, value, bad parameter)
BAD_RANGES = [
    ("cylinder", -1.0, "F", 0.0, "S"),
    ("cylinder", 0.0, "F", 0.0, "S"),
    ("cylinder", 5e-7, "A", 1.0, "S"),
    ("cylinder", 2e6, "A", 1.0, "S"),
    ("cylinder", NAN, "F", 0.0, "S"),
    ("cylinder", INF, "F", 0.0, "S"),
    ("sphere", -INF, "F", 0.0, "S"),
    ("cylinder", 1.0, "A", -1.0, "A"),
    ("sphere", 1.0, "A", -0.5, "A"),
    ("cylinder", 1.0, "A", NAN, "A"),
    ("cylinder", 1.0, "A", 2e9, "A"),
    ("cylinder", 1.0, "F", INF, "F"),
    ("sphere", 1.0, "F", -2e12, "F"),
    ("cylinder", 1.0, "F", NAN, "F"),
]


@pytest.mark.parametrize("case", BAD_RANGES, ids=lambda c: "-".join(map(str, c)))
def test_bad_parameter_raises_the_library_message(cli, case):
    geometry, S, given, value, bad = case
    with pytest.raises(ValueError) as info:
        solve(geometry, S, given, value)
    got = str(info.value)
    bad_value = S if bad == "S" else value
    assert got == f"invalid {NAMES[bad]} = {shown(bad_value)}: {RANGES[bad]}"
    # the CLI's parser names the same parameter and the same range
    line = cli.error(*cli_args(geometry, S, given, value))
    assert line.startswith("error: invalid value ")
    assert f"for '{CLI_FLAGS[bad]}'" in line and line.endswith(RANGES[bad])
    # and the sweep reports it the same way
    with pytest.raises(ValueError, match=re.escape(got)):
        if bad == "S":
            elastocap.sweep(geometry, S, 1.0, 3, **{given: value})
        else:
            elastocap.sweep(geometry, 0.1, 1.0, 3, **{given: value})


@pytest.mark.parametrize("geometry", ["cylinder", "sphere"])
def test_load_without_solution_matches_cli_exactly(cli, geometry):
    with pytest.raises(ValueError) as info:
        SOLVERS[geometry](1.0, F=10.0)
    msg = str(info.value)
    assert msg.startswith("no solution: F (load) = 10 needs A < 0 at S = 1")
    assert cli.error(geometry, "-S", "1", "-F", "10") == f"error: {msg}"
    with pytest.raises(ValueError) as info:
        elastocap.sweep(geometry, 0.01, 1.0, 3, F=10.0)
    assert cli.error("sweep", geometry, "-F", "10", "--tension-min", "0.01", "--tension-max",
                     "1", "--points", "3") == f"error: {info.value}"


@pytest.mark.parametrize("fn", [elastocap.cylinder, elastocap.sphere])
def test_both_or_neither_of_A_and_F(cli, fn):
    for kwargs in [dict(A=1.0, F=0.0), dict()]:
        with pytest.raises(ValueError) as info:
            fn(1.0, **kwargs)
        msg = str(info.value)
        assert "A (adhesion number)" in msg and "F (load)" in msg
        assert ("not both" in msg) == bool(kwargs) and ("neither" in msg) != bool(kwargs)
        with pytest.raises(ValueError, match=re.escape(msg)):
            elastocap.sweep(fn.__name__, 0.1, 1.0, 2, **kwargs)
    both = cli.error("cylinder", "-S", "1", "-A", "1", "-F", "0")
    neither = cli.error("cylinder", "-S", "1")
    for line in (both, neither):
        assert "--adhesion <A>" in line and "--load <F>" in line
    # positional A and F work too
    assert elastocap.cylinder(1.0, 1.0).F == elastocap.cylinder(1.0, A=1.0).F
    assert elastocap.cylinder(1.0, None, 0.0).A == elastocap.cylinder(1.0, F=0.0).A


def test_bad_step(cli):
    for step in [0.01, 1.0, NAN, -0.3]:
        with pytest.raises(ValueError) as info:
            elastocap.cylinder(1.0, F=0.0, step=step)
        assert str(info.value) == f"invalid h (sinc step) = {shown(step)}: {RANGE_STEP}"
        with pytest.raises(ValueError, match=re.escape(str(info.value))):
            elastocap.sweep("sphere", 0.1, 1.0, 2, F=0.0, step=step)
    line = cli.error("cylinder", "-S", "1", "-F", "0", "--step", "1")
    assert "'--step <H>'" in line and line.endswith(RANGE_STEP)


def test_bad_profile_points_and_positions(cli, tmp_path):
    sol = elastocap.cylinder(0.1, F=0.0)
    for n in [1, 0, -5, 1_000_001]:
        with pytest.raises(ValueError) as info:
            sol.profile(points=n)
        assert str(info.value) == (
            f"invalid points (number of profile points) = {n}: must be an integer in [2, 1000000]"
        )
    line = cli.error("cylinder", "-S", "0.1", "-F", "0", "--points", "1", "--profile",
                     tmp_path / "p.csv")
    assert "'--points <N>'" in line and "2..=1000000" in line
    for x in [1.0, -0.5, NAN, INF, 1e151]:
        with pytest.raises(ValueError) as info:
            sol.evaluate(np.array([0.5, x]))
        assert str(info.value) == (
            f"invalid X (position) = {shown(x)}: must be 0 <= X <= 1e150 and X != 1 "
            "(the kernels square X)"
        )
    for g in [0.0, -1e-3, NAN, 1e151]:
        with pytest.raises(ValueError) as info:
            sol.evaluate_gap(g)
        assert str(info.value) == (
            f"invalid X - 1 (gap) = {shown(g)}: must be > 0 and <= 1e150 (the kernels square X)"
        )
    with pytest.raises(TypeError):
        sol.profile(points=2.5)


def test_bad_sweep_arguments(cli):
    def err(*a, **k):
        with pytest.raises(ValueError) as info:
            elastocap.sweep(*a, **k)
        return str(info.value)

    assert err("cylinder", 2.0, 1.0, 3, F=0.0) == "invalid S_min 2 > S_max 1: need S_min <= S_max"
    assert cli.error("sweep", "cylinder", "-F", "0", "--tension-min", "2", "--tension-max", "1",
                     "--points", "3") == (
        "error: invalid --tension-min 2 > --tension-max 1: need tension-min <= tension-max")
    assert err("cylinder", 1.0, 2.0, 0, F=0.0) == (
        "invalid points (number of values of S) = 0: must be an integer in [1, 1000000]")
    assert err("cylinder", 1.0, 2.0, 3, F=0.0, threads=0) == (
        "invalid threads (worker threads) = 0: must be an integer in [1, 256]")
    assert err("cylinder", 1.0, 2.0, 3, F=0.0, threads=257) == (
        "invalid threads (worker threads) = 257: must be an integer in [1, 256]")
    assert err("cone", 1.0, 2.0, 3, F=0.0) == 'invalid geometry "cone": must be "cylinder" or "sphere"'
    assert err("sphere", 1.0, 2e6, 3, A=1.0) == f"invalid S (surface tension number) = 2000000: {RANGE_S}"
    for line in [
        cli.error("sweep", "cylinder", "-F", "0", "--tension-min", "1", "--tension-max", "2",
                  "--points", "0"),
        cli.error("sweep", "cylinder", "-F", "0", "--tension-min", "1", "--tension-max", "2",
                  "--points", "3", "--threads", "0"),
        cli.error("sweep", "cone", "-F", "0"),
    ]:
        assert line.startswith("error: ")


def test_bad_zeta(cli):
    for z in [-1.0, NAN, INF, -INF]:
        with pytest.raises(ValueError) as info:
            elastocap.similarity(np.array([1.0, z]))
        assert str(info.value) == f"invalid zeta = {shown(z)}: expected a finite zeta >= 0"
        with pytest.raises(ValueError):
            elastocap.similarity(z)
    line = cli.error("similarity", "--at", "1,-1")
    assert "'--at <Z1,Z2,...>'" in line and "must be finite" in line


def test_wrong_types_raise_type_error():
    with pytest.raises(TypeError):
        elastocap.cylinder("0.1", F=0.0)
    with pytest.raises(TypeError):
        elastocap.cylinder(0.1, F="0")
    with pytest.raises(TypeError):
        elastocap.sweep(1, 0.1, 1.0, 3, F=0.0)
    with pytest.raises(TypeError):
        elastocap.cylinder(0.1, F=0.0, steps=0.2)


# ------------------------------------------------------------------------------------------
# determinism and threads
# ------------------------------------------------------------------------------------------


def test_deterministic():
    a, b = elastocap.sphere(0.02, F=0.1), elastocap.sphere(0.02, F=0.1)
    assert a.as_dict() == b.as_dict()
    pa, pb = a.profile(50), b.profile(50)
    for name in ["H", "u", "H2", "stress", "H_error", "stress_error"]:
        assert same(getattr(pa, name), getattr(pb, name))
    s1 = elastocap.sweep("cylinder", 1e-4, 1e4, 17, A=2.0, threads=1)
    for threads in [2, 3, 17]:
        s = elastocap.sweep("cylinder", 1e-4, 1e4, 17, A=2.0, threads=threads)
        for name in ["S", "A", "F", "error_estimate", "u_edge", "indentation", "unknowns"]:
            assert same(getattr(s, name), getattr(s1, name)), (threads, name)


def test_python_threads_give_the_same_results():
    tensions = [1e-5, 1e-3, 0.1, 1.0, 10.0, 1e3]
    serial = [elastocap.cylinder(S, F=0.0).A for S in tensions]
    with ThreadPoolExecutor(max_workers=3) as pool:
        parallel = list(pool.map(lambda S: elastocap.cylinder(S, F=0.0).A, tensions))
    assert parallel == serial


def test_solves_release_the_gil():
    """While a sweep runs in another thread, this thread keeps running Python code."""
    done = threading.Event()
    result = {}

    def work():
        t0 = time.perf_counter()
        result["sweep"] = elastocap.sweep("sphere", 1e-4, 1e2, 48, F=0.0)
        result["time"] = time.perf_counter() - t0
        done.set()

    worker = threading.Thread(target=work)
    stamps = []
    worker.start()
    while not done.is_set():
        stamps.append(time.perf_counter())
    worker.join()
    gaps = np.diff(stamps) if len(stamps) > 1 else np.array([result["time"]])
    assert result["time"] > 0.05, "sweep too fast to tell"
    # with the GIL held the loop would stall for the whole sweep
    assert gaps.max() < 0.5 * result["time"], (gaps.max(), result["time"])
    assert len(result["sweep"]) == 48


# ------------------------------------------------------------------------------------------
# documentation: README example, docstrings, stubs
# ------------------------------------------------------------------------------------------


def python_blocks(path: Path):
    text = path.read_text(encoding="utf-8")
    return [b for b in re.findall(r"```python\n(.*?)```", text, re.S) if "import elastocap" in b]


def readme_examples():
    found = []
    for path in [REPO / "docs" / "python-section.md", REPO / "README.md"]:
        if path.is_file():
            found += [(path.name, i, b) for i, b in enumerate(python_blocks(path))]
    return found


def test_readme_example_is_present():
    assert any(name == "python-section.md" for name, _, _ in readme_examples())


@pytest.mark.parametrize("name, index, code", readme_examples(),
                         ids=lambda v: v if isinstance(v, str) and len(v) < 40 else None)
def test_readme_example_runs_and_plots(tmp_path, name, index, code):
    import matplotlib  # noqa: F401  (the CI venv installs it: the example must run)

    script = tmp_path / "example.py"
    script.write_text(code, encoding="utf-8")
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    pngs = list(tmp_path.glob("*.png"))
    assert pngs, "the example saves a figure"
    data = pngs[0].read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_docstrings_and_their_examples():
    for obj in [elastocap, elastocap.cylinder, elastocap.sphere, elastocap.sweep,
                elastocap.similarity, elastocap.Solution, elastocap.Profile, elastocap.Sweep,
                elastocap.Similarity, elastocap.Solution.profile, elastocap.Solution.evaluate]:
        assert obj.__doc__ and len(obj.__doc__) > 40, obj
    assert "S, A=None, F=None" in elastocap.cylinder.__text_signature__
    for obj in [elastocap, elastocap.cylinder]:
        finder = doctest.DocTestFinder(exclude_empty=False)
        runner = doctest.DocTestRunner()
        for test in finder.find(obj, name=getattr(obj, "__name__", "obj"),
                                globs={"elastocap": elastocap}):
            if test.examples:
                runner.run(test)
        assert runner.failures == 0 and runner.tries > 0, obj


def test_stubs_and_marker_are_installed():
    pkg = Path(elastocap.__file__).parent
    assert (pkg / "py.typed").is_file()
    stub = (pkg / "_elastocap.pyi").read_text(encoding="utf-8")
    physical = (pkg / "_physical.py").read_text(encoding="utf-8")
    for name in elastocap.__all__:
        if not name.startswith("_") and not name.isupper():
            source = physical if name in elastocap._physical.__all__ else stub
            assert re.search(rf"^(def|class) {name}\b", source, re.M), name
    # the stub names every public attribute of the classes
    sol = elastocap.cylinder(1.0, A=1.0)
    for key in sol.as_dict():
        assert re.search(rf"def {key}\(self\)", stub), key
    for key in sol.profile(3).as_dict():
        assert re.search(rf"\b{key}\b", stub), key


# ------------------------------------------------------------------------------------------
# elastic layers (docs/layers.md)
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "kw, flags",
    [
        ({"layer": 1.0}, ["--layer", "1"]),
        ({"layer": 0.3, "base": "sliding", "poisson": 0.3},
         ["--layer", "0.3", "--base", "sliding", "--poisson", "0.3"]),
        ({"layer": 30.0, "poisson": 0.0}, ["--layer", "30", "--poisson", "0"]),
    ],
)
def test_layer_solution_matches_cli_json(cli, kw, flags):
    sol = elastocap.cylinder(0.1, F=0.0, **kw)
    ref = cli.json("cylinder", "-S", "0.1", "-F", "0", *flags)
    d = sol.as_dict()
    for key, value in d.items():
        assert value == ref[key], key
    assert sol.substrate == ref["substrate"]
    assert sol.substrate["kind"] == "layer"
    assert sol.substrate["thickness"] == kw["layer"]
    assert sol.substrate["base"] == kw.get("base", "bonded")
    assert sol.substrate["poisson"] == kw.get("poisson", 0.5)
    assert elastocap.cylinder(0.1, F=0.0).substrate == {"kind": "half-space"}


@pytest.mark.parametrize(
    "kw, flags",
    [
        ({"layer": 1.0}, ["--layer", "1"]),
        ({"layer": 0.5, "base": "sliding"}, ["--layer", "0.5", "--base", "sliding"]),
    ],
)
def test_sphere_on_a_layer_matches_cli_json(cli, kw, flags):
    sol = elastocap.sphere(0.1, F=0.0, **kw)
    ref = cli.json("sphere", "-S", "0.1", "-F", "0", *flags)
    d = sol.as_dict()
    for key, value in d.items():
        assert value == ref[key], key
    assert sol.substrate["kind"] == "layer"
    # a layer is stiffer than the half-space: holding the contact at zero load takes more adhesion
    assert sol.A > elastocap.sphere(0.1, F=0.0).A


def test_layer_sweep_matches_single_solves():
    sw = elastocap.sweep("cylinder", 0.01, 1.0, 3, A=0.5, layer=2.0, base="sliding")
    for i, s in enumerate(sw.S):
        sol = elastocap.cylinder(float(s), A=0.5, layer=2.0, base="sliding")
        assert sw.F[i] == sol.F


def test_bad_layer_keywords_raise_the_library_message(cli):
    with pytest.raises(ValueError, match=re.escape("invalid T (thickness number t/l) = 0: must be finite and in [0.01, 10000]")):
        elastocap.cylinder(1.0, F=0.0, layer=0.0)
    with pytest.raises(ValueError, match=re.escape("invalid nu (Poisson ratio of the layer) = 0.6")):
        elastocap.cylinder(1.0, F=0.0, layer=1.0, poisson=0.6)
    with pytest.raises(ValueError, match="invalid base 'glued': must be one of bonded, sliding"):
        elastocap.cylinder(1.0, F=0.0, layer=1.0, base="glued")
    with pytest.raises(ValueError, match="give its thickness number layer="):
        elastocap.cylinder(1.0, F=0.0, base="sliding")
    with pytest.raises(ValueError, match="too thin"):
        elastocap.sphere(1e4, F=0.0, layer=0.01)
    with pytest.raises(ValueError, match="too thin"):
        elastocap.cylinder(1e4, F=0.0, layer=0.01)
