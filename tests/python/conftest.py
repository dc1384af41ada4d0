"""Fixtures of the Python tests: the `elastocap` command line, to compare with.

The binary is `$ELASTOCAP_BIN` (set by `.ci/python.sh` after a fresh `cargo build --release`);
without it, `$CARGO_TARGET_DIR/release/elastocap` or `target/release/elastocap` if present, else
it is built with `cargo build --release -p elastocap-cli`.
"""

import csv
import io
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _find_cli() -> Path:
    env = os.environ.get("ELASTOCAP_BIN")
    if env:
        path = Path(env)
        if not path.is_file():
            raise RuntimeError(f"ELASTOCAP_BIN={env} is not a file")
        return path
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    if not target.is_absolute():
        target = REPO / target
    path = target / "release" / "elastocap"
    if not path.is_file():
        cargo = shutil.which("cargo")
        if cargo is None:
            raise RuntimeError("no elastocap binary: set ELASTOCAP_BIN or install cargo")
        subprocess.run(
            [cargo, "build", "--release", "-q", "-p", "elastocap-cli"], cwd=REPO, check=True
        )
    return path


class Cli:
    """Runs the `elastocap` binary."""

    def __init__(self, path: Path):
        self.path = path

    def run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(self.path), *map(str, args)], capture_output=True, text=True, timeout=600
        )

    def ok(self, *args: str) -> str:
        r = self.run(*args)
        assert r.returncode == 0, f"elastocap {' '.join(map(str, args))}: {r.stderr}"
        return r.stdout

    def json(self, *args: str) -> dict:
        return json.loads(self.ok(*args, "--json"))

    def error(self, *args: str) -> str:
        """The one-line error message of a failing invocation (stderr, without the newline)."""
        r = self.run(*args)
        assert r.returncode != 0, f"elastocap {' '.join(map(str, args))} succeeded"
        assert r.stdout == ""
        lines = r.stderr.splitlines()
        assert len(lines) == 1, r.stderr
        return lines[0]


def read_csv(text: str) -> dict:
    """CSV text → dict of column name → list of cells (str)."""
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    return {name: [r[i] for r in body] for i, name in enumerate(header)}


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_find_cli())
