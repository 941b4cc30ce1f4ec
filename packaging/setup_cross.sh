#!/usr/bin/env bash
# Installs (once) what the cross-builds and their emulated tests need, skipping what is present.
# For each cross platform in KINGPIN_PLATFORMS (default "linux64 win64 aarch64"):
#   win64:   the Rust target x86_64-pc-windows-gnu; mingw-w64 (linker for Rust, compiler for the
#            C harness, objdump for the import table); wine64, with a headless WINEPREFIX
#            initialised once.
#   aarch64: the Rust target aarch64-unknown-linux-gnu; gcc-aarch64-linux-gnu (linker, C
#            compiler for the harness, objdump/readelf), g++-aarch64-linux-gnu (the C++ rig
#            example for ARM), libc6-dev-arm64-cross (the arm64 glibc under
#            /usr/aarch64-linux-gnu, also the sysroot qemu loads from); qemu-user (qemu-aarch64,
#            runs the harness and the rig on this x86-64 machine).
# Idempotent and non-interactive; apt-get needs root (CI runs as root). Prints nothing when all
# is already there except one summary line on stderr.
# Set KINGPIN_PLATFORMS=linux64 to skip everything (no cross build wanted).
set -euo pipefail

platforms=${KINGPIN_PLATFORMS:-linux64 win64 aarch64}
want() { case " $platforms " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }
if ! want win64 && ! want aarch64; then
  echo "setup_cross: KINGPIN_PLATFORMS='$platforms' has no cross platform, nothing to install" >&2
  exit 0
fi

add_target() {
  if ! rustup target list --installed | grep -qx "$1"; then
    echo "setup_cross: rustup target add $1" >&2
    rustup target add "$1" >&2
  fi
}

# Debian package -> a file it installs that proves it is present.
declare -A probe=()
if want win64; then
  add_target x86_64-pc-windows-gnu
  # wine64 holds the 64-bit loader; wine holds the /usr/bin/wine launcher and wineboot.
  probe[gcc-mingw-w64-x86-64]=/usr/bin/x86_64-w64-mingw32-gcc-posix  # the metapackage brings -win32 and -posix
  probe[binutils-mingw-w64-x86-64]=/usr/bin/x86_64-w64-mingw32-objdump
  probe[wine64]=/usr/lib/wine/wine64
  probe[wine]=/usr/bin/wine
fi
if want aarch64; then
  add_target aarch64-unknown-linux-gnu
  probe[gcc-aarch64-linux-gnu]=/usr/bin/aarch64-linux-gnu-gcc
  probe[g++-aarch64-linux-gnu]=/usr/bin/aarch64-linux-gnu-g++
  probe[libc6-dev-arm64-cross]=/usr/aarch64-linux-gnu/lib/libc.so
  probe[qemu-user]=/usr/bin/qemu-aarch64
fi
missing=()
for pkg in "${!probe[@]}"; do
  [ -e "${probe[$pkg]}" ] || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup_cross: need root to install: ${missing[*]} (run: sudo apt-get install -y ${missing[*]})" >&2
    exit 1
  fi
  echo "setup_cross: apt-get install ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  # No recommends: they would pull wine32 (needs i386 multiarch) and desktop integration.
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

summary=()
if want win64; then
  # A headless wine prefix, initialised once. No display: wineboot needs none with WINEDEBUG=-all
  # and the mono/gecko installers disabled (they would prompt).
  export WINEDEBUG=-all
  export WINEPREFIX=${WINEPREFIX:-${HOME:-/root}/.wine-kingpin}
  export WINEDLLOVERRIDES="mscoree,mshtml="
  if [ ! -f "$WINEPREFIX/system.reg" ]; then
    echo "setup_cross: wineboot --init ($WINEPREFIX)" >&2
    DISPLAY= wineboot --init >&2 2>/dev/null || { echo "setup_cross: wineboot --init failed" >&2; exit 1; }
    wineserver -w
  fi
  # Wine 8.0 (Debian 12) lacks bcryptprimitives.dll, a Windows 10+ system DLL that Rust's std
  # imports (ProcessPrng). Give the test prefix a stand-in built from tests/c/wine/ (never shipped).
  shim_src="$(cd "$(dirname "$0")/.." && pwd)/tests/c/wine/bcryptprimitives.c"
  shim="$WINEPREFIX/drive_c/windows/system32/bcryptprimitives.dll"
  if ! compgen -G "/usr/lib/*/wine/x86_64-windows/bcryptprimitives.dll" > /dev/null \
    && ! compgen -G "/usr/lib/wine/x86_64-windows/bcryptprimitives.dll" > /dev/null \
    && { [ ! -f "$shim" ] || [ "$shim_src" -nt "$shim" ]; }; then
    echo "setup_cross: wine has no bcryptprimitives.dll; installing the stand-in into $WINEPREFIX" >&2
    x86_64-w64-mingw32-gcc -O2 -shared -static-libgcc "$shim_src" -o "$shim" -lbcrypt
  fi
  summary+=("win64: x86_64-pc-windows-gnu, $(x86_64-w64-mingw32-gcc -dumpversion) mingw-w64, $(wine --version), WINEPREFIX=$WINEPREFIX")
fi
if want aarch64; then
  summary+=("aarch64: aarch64-unknown-linux-gnu, aarch64-linux-gnu-gcc $(aarch64-linux-gnu-gcc -dumpversion), $(qemu-aarch64 --version | head -n 1)")
fi
( IFS=';'; echo "setup_cross: ready (${summary[*]})" | sed 's/;/; /g' >&2 )
