#!/usr/bin/env bash
# Builds the Python package kingpin (the abi3 wheel of python/, maturin from the project's venv)
# into target/wheels and installs it into that venv. Usage: python/build_wheel.sh [VENV]
# (default: the venv of tests/venv.sh). Prints the wheel's path.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
venv=${1:-$(bash tests/venv.sh)}
out="$root/target/wheels"
mkdir -p "$out"
rm -f "$out"/kingpin-*.whl
# PYO3_PYTHON: the interpreter PyO3's build configuration asks (abi3: any CPython >= 3.9).
PYO3_PYTHON="$venv/bin/python" "$venv/bin/maturin" build --release --locked --quiet \
  -m python/Cargo.toml --interpreter "$venv/bin/python" -o "$out" >&2
wheel=$(ls "$out"/kingpin-*-abi3-*.whl)
"$venv/bin/pip" install --quiet --disable-pip-version-check --force-reinstall --no-deps "$wheel" >&2
echo "$wheel"
