#!/usr/bin/env bash
# Cross-builds the FMU binary for Windows x86-64 with mingw-w64 and puts it into an FMU staging
# directory as binaries/win64/<MODEL_IDENTIFIER>.dll. Called by packaging/build_fmu.sh; can be
# run alone:  packaging/build_win64.sh STAGING_DIR [MODEL_IDENTIFIER]
# Installs the cross toolchain first if it is missing (packaging/setup_cross.sh, idempotent).
# Link flags (static libgcc/winpthread) live in .cargo/config.toml.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
staging=${1:?usage: build_win64.sh STAGING_DIR [MODEL_IDENTIFIER]}
model_identifier=${2:-TractorSemitrailer}
. "$root/packaging/cross_build.sh"
cross_build build_win64 win64 x86_64-pc-windows-gnu kingpin.dll win64 \
  "a PE32+ x86-64 DLL" 'file format pei-x86-64' x86_64-w64-mingw32-objdump -f
