#!/usr/bin/env bash
# CI for the Python package: builds the wheel (pip install . → maturin) into a fresh virtual
# environment and runs the pytest suite in tests/python, which compares it with the CLI.
# Exits non-zero on any failure, including "no tests collected" (pytest exit code 5).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
python=${PYTHON:-python3}
export PYTHONDONTWRITEBYTECODE=1

venv=$(mktemp -d "${TMPDIR:-/tmp}/elastocap-venv.XXXXXX")
trap 'rm -rf "$venv"' EXIT
echo "== fresh venv ($("$python" --version 2>&1)) in $venv"
"$python" -m venv "$venv"
py="$venv/bin/python"
# afmformats: the AFM reader whose datasets elastocap.afm converts (tests/python/test_afm.py)
"$py" -m pip install --quiet --disable-pip-version-check maturin pytest numpy matplotlib afmformats

echo "== cargo build --release -p elastocap-cli (the CLI the tests compare with)"
cargo build --release -p elastocap-cli
target=${CARGO_TARGET_DIR:-$repo/target}
case $target in /*) ;; *) target=$repo/$target ;; esac
export ELASTOCAP_BIN=$target/release/elastocap
test -x "$ELASTOCAP_BIN"

echo "== pip install . (maturin builds crates/elastocap-py in release)"
"$py" -m pip install --disable-pip-version-check .
# the tests must import the installed package, not a source tree
(cd "$venv" && "$py" -c 'import elastocap, sys; print("elastocap", elastocap.__version__, "from", elastocap.__file__); sys.exit(not elastocap.__file__.startswith(sys.prefix))')

echo "== pytest tests/python"
status=0
"$py" -m pytest -p no:cacheprovider -ra tests/python || status=$?
if [ "$status" -eq 5 ]; then
    echo "error: pytest collected no tests" >&2
    exit 1
fi
exit "$status"
