# Shared by the *_instructions.sh scripts (sourced, not run): the bench binary and callgrind's
# instruction counts, which do not depend on the machine's load.

# need_valgrind SCRIPT: exit 2 with a message naming SCRIPT when valgrind is missing.
need_valgrind() {
  command -v valgrind > /dev/null || { echo "$1: valgrind is not installed" >&2; exit 2; }
}

# bench_binary NAME: builds the bench target NAME and prints the path of its executable.
bench_binary() {
  cargo bench --bench "$1" --no-run --quiet 2>/dev/null || cargo bench --bench "$1" --no-run >&2
  cargo bench --bench "$1" --no-run --message-format=json 2>/dev/null | python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("target", {}).get("name") == sys.argv[1] and m.get("executable"):
        print(m["executable"])
' "$1"
}

# callgrind_total OUT_DIR BIN ARGS...: the program's total instructions for one run of BIN.
callgrind_total() {
  local out=$1
  shift
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$@" > /dev/null 2> "$out/log" \
    || { tail -20 "$out/log" >&2; exit 1; }
  callgrind_annotate "$out/cg" 2> /dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
}

# callgrind_setup SCRIPT BENCH: for SCRIPT, checks for valgrind, builds the bench target BENCH
# and sets `bin` (its executable) and `out` (a scratch directory removed on exit).
callgrind_setup() {
  need_valgrind "$1"
  bin=$(bench_binary "$2")
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
}

# per_step STEPS ARGS...: instructions per step of `$bin 1 STEPS ARGS...` (after callgrind_setup),
# one decimal: (run of STEPS steps - run of 0 steps) / STEPS, so construction and warm-up cancel.
per_step() {
  local steps=$1 n z
  shift
  n=$(callgrind_total "$out" "$bin" 1 "$steps" "$@")
  z=$(callgrind_total "$out" "$bin" 1 0 "$@")
  python3 -c "print(f'{($n - $z) / $steps:.1f}')"
}
