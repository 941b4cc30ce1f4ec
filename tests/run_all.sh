#!/usr/bin/env bash
# The one command that runs every test: Rust unit/integration tests, then the FMU-level tests
# (fmpy, C harnesses) against a freshly packaged .fmu. Installs what it needs itself.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
venv=$(bash tests/venv.sh)
export KINGPIN_PYTHON="$venv/bin/python"

# Cross toolchains for the win64 binary and its wine tests and for the aarch64 binary and its
# qemu tests (skips what is installed; nothing when KINGPIN_PLATFORMS has neither).
echo "== cross toolchain"
./packaging/setup_cross.sh

# rustfmt, clippy and valgrind (skips what is installed; under CI=true a missing tool fails here).
echo "== test tools"
bash tests/setup_tools.sh

# Every workspace member: the library (incl. tests/core/value_references.rs), kingpin-cli, and
# kingpin-tools (fmu-gen's drift tests: the committed generated files match the code).
echo "== cargo test"
cargo test --profile ci-test --locked 2>&1

echo "== lint (rustfmt, clippy with warnings as errors)"
if cargo fmt --version > /dev/null 2>&1 && cargo clippy --version > /dev/null 2>&1; then
  cargo fmt --check
  cargo clippy --profile ci-test --locked --all-targets -- -D warnings 2>&1
  # The Python package is no default member (building it needs Python): linted on its own.
  PYO3_PYTHON="$venv/bin/python" cargo clippy --profile ci-test --locked -p kingpin-python --all-targets -- -D warnings 2>&1
elif [ "${CI:-}" = "true" ]; then
  echo "lint: rustfmt or clippy is not installed with this toolchain: CI must lint" >&2
  exit 1
else
  echo "lint: rustfmt or clippy is not installed with this toolchain; lint NOT run" >&2
fi

echo "== release binaries and examples (CLI kingpin, fmu-gen of tools/ and the RPC III tool the Python tests call)"
cargo build --release --locked --bins --examples

if [ -x packaging/build_fmu.sh ]; then
  echo "== build FMU"
  ./packaging/build_fmu.sh
fi

# The README's main job, exactly as a new user runs it on a fresh clone. It reuses the build above
# (cargo and the FMU packaging find nothing to rebuild), so it costs only its own fmpy run and
# the Python wheel (built with maturin and installed into .venv: tests/python/test_python_*.py
# test that package); a failure in any of its steps fails CI (set -e).
echo "== main job (./run.sh)"
./run.sh

if compgen -G "tests/python/test_*.py" > /dev/null; then
  echo "== pytest"
  "$venv/bin/python" -m pytest -q tests/python
fi
