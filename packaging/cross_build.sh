# Shared by build_win64.sh and build_aarch64.sh (sourced, not run): the cross build of the FMU
# library for one platform and its copy into an FMU staging directory.

# cross_build SCRIPT PLATFORM TARGET LIBRARY FOLDER WHAT PATTERN INSPECT...
#   Installs PLATFORM's toolchain when missing (packaging/setup_cross.sh, idempotent), builds the
#   library for the Rust TARGET, checks that `INSPECT... LIBRARY_PATH` prints a line matching
#   PATTERN (else exits 1: "SCRIPT: LIBRARY_PATH is not WHAT"), and copies it to
#   $staging/binaries/FOLDER/$model_identifier.<LIBRARY's extension>. Needs $root, $staging and
#   $model_identifier set by the script.
cross_build() {
  local script=$1 platform=$2 target=$3 library=$4 folder=$5 what=$6 pattern=$7
  shift 7
  KINGPIN_PLATFORMS="$platform" "$root/packaging/setup_cross.sh"
  cd "$root"
  # RUSTFLAGS/CARGO_ENCODED_RUSTFLAGS from the environment would replace the target's rustflags of
  # .cargo/config.toml (cargo takes only one source): the static-runtime flags of win64 would be
  # silently dropped, and host-only flags such as -C target-cpu=native would be wrong here.
  env -u RUSTFLAGS -u CARGO_ENCODED_RUSTFLAGS \
    cargo build --release --locked -p kingpin --lib --target "$target" >&2
  local built="${CARGO_TARGET_DIR:-$root/target}/$target/release/$library"
  if ! "$@" "$built" | grep -q "$pattern"; then
    echo "$script: $built is not $what" >&2
    exit 1
  fi
  local dest="$staging/binaries/$folder/$model_identifier.${library##*.}"
  mkdir -p "$staging/binaries/$folder"
  cp "$built" "$dest"
  echo "$script: $dest" >&2
}
