#!/usr/bin/env bash
# Instruction counts of whole runs: one `seqasub run FILE --seed 1` per shipped hierarchy under
# callgrind (RAYON_NUM_THREADS=1; the count is every thread's), printed as a Markdown table.
# Counts repeat to the digit for the same binary and inputs, on a busy machine too: compare
# builds by them (docs/performance.md). Needs valgrind.
#
#   benches/instructions.sh                       # target/release/seqasub, every shipped file
#   benches/instructions.sh BIN hand_table peg_in_hole
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/seqasub}
shift || true
if [ $# -eq 0 ]; then
    set -- hand_table peg_in_hole box_on_table yawed_box mug shelf bracket_6dof
fi
command -v valgrind >/dev/null || { echo "error: valgrind is not installed" >&2; exit 2; }
[ -x "$bin" ] || { echo "error: $bin is not built (cargo build --release)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| hierarchy | instructions (seed 1) |"
echo "|---|---|"
for name in "$@"; do
    file=hierarchies/$name.hier
    RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out/cg" \
        "$bin" run "$file" --seed 1 --quiet >"$out/stdout" 2>"$out/stderr" \
        || { echo "error: $file failed:" >&2; tail -3 "$out/stderr" >&2; exit 1; }
    total=$(grep -E '^summary:|^totals:' "$out/cg" | head -1 | awk '{print $2}')
    awk -v n="$name" -v t="$total" 'BEGIN { printf "| `%s.hier` | %.1f M |\n", n, t / 1e6 }'
done
