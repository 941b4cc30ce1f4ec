#!/usr/bin/env bash
# Builds the release library and packages target/fmu/TractorSemitrailer.fmu (FMI 2.0):
#   modelDescription.xml, binaries/<platform>/TractorSemitrailer.<ext>, documentation/index.html
#   (with Figs. 10 and 11 of `kingpin plot` inline as SVG)
# and target/fmu/TractorSemitrailer_fmi3.fmu (FMI 3.0): modelDescription/fmi3/modelDescription.xml,
#   the same binaries (one library exports both editions) under the FMI 3 platform names
#   x86_64-linux / x86_64-windows / aarch64-linux, the same documentation.
# Platforms: KINGPIN_PLATFORMS (space-separated, default "linux64 win64 aarch64"); add one by
# writing a build_<platform> function that puts the binary into "$stage/binaries/<folder>/".
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
model_identifier=TractorSemitrailer
platforms=${KINGPIN_PLATFORMS:-linux64 win64 aarch64}
out_dir="$root/target/fmu"
stage="$out_dir/stage"

build_linux64() {
  cargo build --release --locked -p kingpin --lib
  local dir="$stage/binaries/linux64"
  mkdir -p "$dir"
  # modelIdentifier is the binary's name (FMI 2.0 §2.1): libkingpin.so -> TractorSemitrailer.so
  cp "${CARGO_TARGET_DIR:-$root/target}/release/libkingpin.so" "$dir/$model_identifier.so"
}

# Cross-built with mingw-w64 (docs/platforms.md); installs its toolchain when missing.
build_win64() {
  "$root/packaging/build_win64.sh" "$stage" "$model_identifier"
}

# Linux on 64-bit ARM, cross-built with gcc-aarch64-linux-gnu (docs/platforms.md). FMI 2.0.4 §2.3
# names only x86 platforms (linux64 is x86-64) and prescribes FMI 3.0's platform tuple for any
# other: binaries/aarch64-linux in both archives.
build_aarch64() {
  "$root/packaging/build_aarch64.sh" "$stage" "$model_identifier"
}

rm -rf "$stage"
mkdir -p "$stage/documentation"
# The committed generated files (model description, C header, compiled-in table, frozen VRs) must be
# what the code generates (the binary checks the GUID). fmu-gen is the workspace member tools/.
cargo run --release --locked --quiet -p kingpin-tools --bin fmu-gen -- check
cp modelDescription/modelDescription.xml "$stage/modelDescription.xml"
# documentation/index.html shows |H_F| and S_F inline: the SVGs come from `kingpin plot` (the
# plotting crates belong to the CLI only, never to the FMU library).
figures="$out_dir/figures"
rm -rf "$figures"
cargo run --release --locked --quiet -p kingpin-cli --bin kingpin -- plot --out "$figures" > /dev/null
cargo run --release --locked --quiet -p kingpin-tools --bin fmu-gen -- doc "$stage/documentation/index.html" \
  "$figures/fig10_H_F.svg" "$figures/fig11_S_F.svg"
for p in $platforms; do
  if ! declare -F "build_$p" > /dev/null; then
    echo "build_fmu.sh: unknown platform '$p' in KINGPIN_PLATFORMS (known: $(declare -F | sed -n 's/.* build_//p' | tr '\n' ' '))" >&2
    exit 2
  fi
  "build_$p"
done
# Deterministic zip (sorted entries, fixed timestamps) using Python's zipfile: no zip tool needed.
pack() {
  rm -f "$2"
  python3 - "$1" "$2" <<'PY'
import os, sys, zipfile
stage, fmu = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
    for dirpath, dirnames, filenames in os.walk(stage):
        dirnames.sort()
        for name in sorted(filenames):
            path = os.path.join(dirpath, name)
            info = zipfile.ZipInfo(os.path.relpath(path, stage).replace(os.sep, "/"), (1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            with open(path, "rb") as f:
                z.writestr(info, f.read())
PY
}
fmu="$out_dir/$model_identifier.fmu"
pack "$stage" "$fmu"
echo "wrote $fmu"
# The FMI 3.0 archive: FMI 3 names its platform directories <arch>-<os> (FMI 3.0 §2.5.1.4).
stage3="$out_dir/stage3"
rm -rf "$stage3"
mkdir -p "$stage3"
cp modelDescription/fmi3/modelDescription.xml "$stage3/modelDescription.xml"
cp -r "$stage/documentation" "$stage3/documentation"
for pair in linux64:x86_64-linux win64:x86_64-windows aarch64-linux:aarch64-linux; do
  if [ -d "$stage/binaries/${pair%%:*}" ]; then
    mkdir -p "$stage3/binaries"
    cp -r "$stage/binaries/${pair%%:*}" "$stage3/binaries/${pair##*:}"
  fi
done
fmu3="$out_dir/${model_identifier}_fmi3.fmu"
pack "$stage3" "$fmu3"
echo "wrote $fmu3"
