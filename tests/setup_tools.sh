#!/usr/bin/env bash
# Installs (once) the test tools beyond cargo, skipping what is present: rustfmt and clippy
# (rustup components) for the lint step, valgrind (Debian) for tests/python/test_robust_valgrind.py,
# cmake and g++ (Debian) for tests/python/test_rig_example.py (builds the C++ example examples/rig).
# apt-get needs root (CI runs as root). What cannot be installed is reported; under CI=true that
# fails the run (the step that needs the tool must not be skipped silently), elsewhere the
# tests that need it say they are skipped.
set -euo pipefail

fail=0
need() {  # need TOOL HOW
  echo "setup_tools: $1 is missing and could not be installed ($2)" >&2
  if [ "${CI:-}" = "true" ]; then fail=1; fi
}

for comp in rustfmt clippy; do
  probe=$comp; [ "$comp" = clippy ] && probe=cargo-clippy
  if ! command -v "$probe" > /dev/null 2>&1 || ! cargo "${comp/rustfmt/fmt}" --version > /dev/null 2>&1; then
    echo "setup_tools: rustup component add $comp" >&2
    rustup component add "$comp" >&2 || need "$comp" "rustup component add $comp"
  fi
done

for tool in valgrind cmake g++; do
  if ! command -v "$tool" > /dev/null 2>&1; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get > /dev/null 2>&1; then
      echo "setup_tools: apt-get install $tool" >&2
      export DEBIAN_FRONTEND=noninteractive
      { apt-get update -qq && apt-get install -y -qq --no-install-recommends "$tool"; } >&2 \
        || need "$tool" "apt-get install $tool failed"
    else
      need "$tool" "needs root: sudo apt-get install -y $tool"
    fi
  fi
done
exit $fail
