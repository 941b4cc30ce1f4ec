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
target=x86_64-pc-windows-gnu

KINGPIN_PLATFORMS="win64" "$root/packaging/setup_cross.sh"

cd "$root"
# RUSTFLAGS/CARGO_ENCODED_RUSTFLAGS from the environment would replace the target's rustflags of
# .cargo/config.toml (cargo takes only one source) and silently drop the static-runtime flags.
env -u RUSTFLAGS -u CARGO_ENCODED_RUSTFLAGS \
  cargo build --release --locked -p kingpin --lib --target "$target" >&2
target_dir=${CARGO_TARGET_DIR:-$root/target}
dll="$target_dir/$target/release/kingpin.dll"
if ! x86_64-w64-mingw32-objdump -f "$dll" | grep -q 'file format pei-x86-64'; then
  echo "build_win64: $dll is not a PE32+ x86-64 DLL" >&2
  exit 1
fi
mkdir -p "$staging/binaries/win64"
cp "$dll" "$staging/binaries/win64/$model_identifier.dll"
echo "build_win64: $staging/binaries/win64/$model_identifier.dll" >&2
