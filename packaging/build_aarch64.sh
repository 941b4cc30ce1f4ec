#!/usr/bin/env bash
# Cross-builds the FMU binary for Linux on 64-bit ARM (aarch64, glibc) and puts it into an FMU
# staging directory as binaries/aarch64-linux/<MODEL_IDENTIFIER>.so. Called by
# packaging/build_fmu.sh; can be run alone:  packaging/build_aarch64.sh STAGING_DIR [MODEL_IDENTIFIER]
# "aarch64-linux" is the platform tuple of FMI 3.0 §2.5.1.4.1, which FMI 2.0.4 §2.3 also
# prescribes for platforms other than x86 Windows/Linux/macOS (docs/platforms.md).
# Installs the cross toolchain first if it is missing (packaging/setup_cross.sh, idempotent).
# The linker (aarch64-linux-gnu-gcc) is set in .cargo/config.toml.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
staging=${1:?usage: build_aarch64.sh STAGING_DIR [MODEL_IDENTIFIER]}
model_identifier=${2:-TractorSemitrailer}
. "$root/packaging/cross_build.sh"
cross_build build_aarch64 aarch64 aarch64-unknown-linux-gnu libkingpin.so aarch64-linux \
  "an AArch64 ELF shared object" 'Machine: *AArch64' aarch64-linux-gnu-readelf -h
