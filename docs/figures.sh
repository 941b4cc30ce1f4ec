#!/usr/bin/env bash
# Regenerates the two figures the README shows, docs/fig10_H_F.png (|H_F|) and
# docs/fig12_3sigma_speed.png (3 sigma_F against speed), with `kingpin plot --size 800x500`
# (default parameter set, road C, speeds 5..25 m/s). cli/tests/plot.rs runs this script into a
# temporary directory and checks that the committed files are byte for byte what it writes.
#
#   docs/figures.sh [OUT_DIR]     (default: docs/)
#   KINGPIN=path/to/kingpin docs/figures.sh     use that binary instead of `cargo run --release`
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/docs}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ -n "${KINGPIN:-}" ]; then
  "$KINGPIN" plot --out "$tmp/figures" --size 800x500 > /dev/null
else
  (cd "$root" && cargo run --release --locked --quiet -p kingpin-cli --bin kingpin -- \
    plot --out "$tmp/figures" --size 800x500 > /dev/null)
fi
for name in fig10_H_F fig12_3sigma_speed; do
  cp "$tmp/figures/$name.png" "$out/$name.png"
done
