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
