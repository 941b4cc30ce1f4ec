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
target=aarch64-unknown-linux-gnu

KINGPIN_PLATFORMS="aarch64" "$root/packaging/setup_cross.sh"

cd "$root"
# As build_win64.sh: flags from the environment would replace the target's settings of
# .cargo/config.toml (and host-only flags such as -C target-cpu=native would be wrong here).
env -u RUSTFLAGS -u CARGO_ENCODED_RUSTFLAGS \
  cargo build --release --locked -p kingpin --lib --target "$target" >&2
target_dir=${CARGO_TARGET_DIR:-$root/target}
so="$target_dir/$target/release/libkingpin.so"
if ! aarch64-linux-gnu-readelf -h "$so" | grep -q 'Machine: *AArch64'; then
  echo "build_aarch64: $so is not an AArch64 ELF shared object" >&2
  exit 1
fi
mkdir -p "$staging/binaries/aarch64-linux"
cp "$so" "$staging/binaries/aarch64-linux/$model_identifier.so"
echo "build_aarch64: $staging/binaries/aarch64-linux/$model_identifier.so" >&2
