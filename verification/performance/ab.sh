#!/usr/bin/env bash
# Interleaved A/B of shockchain binaries on one bench case: ROUNDS rounds, in each round every binary
# once (`bench ARGS --repeat 1 --json`, pinned to core $AB_CPU, default 1, when taskset exists); prints
# per binary the median wall time of the rounds, the speed-up of each against the first binary (its
# median over this one's) and the checksum_full_m values seen, which must be one value, the same for all
# binaries, for the A/B to compare the same arithmetic. Exits 1 when the checksums differ.
# This machine's speed drifts by up to 1.4x within an hour (docs/PERFORMANCE.md), so only ratios from
# one run of this script are comparable.
# Usage: ab.sh ROUNDS "BENCH ARGS" BIN_A BIN_B [BIN ...]
#   e.g. verification/performance/ab.sh 9 "--case paper --n 100 --steps 100000" old/shockchain build/shockchain
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: ab.sh ROUNDS \"BENCH ARGS\" BIN_A BIN_B [BIN ...]" >&2
  exit 2
fi
rounds=$1 args=$2
shift 2
case $rounds in '' | *[!0-9]*) rounds_ok=0 ;; *) rounds_ok=$((10#$rounds >= 1)) ;; esac
[ "$rounds_ok" -eq 1 ] || { echo "ab.sh: ROUNDS = '$rounds': valid range integer >= 1" >&2; exit 2; }
pin=()
command -v taskset > /dev/null && pin=(taskset -c "${AB_CPU:-1}")
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for _ in $(seq "$rounds"); do
  i=0
  for b in "$@"; do
    # shellcheck disable=SC2086
    j=$("${pin[@]}" "$b" bench $args --repeat 1 --json) || { echo "ab.sh: '$b bench $args' failed" >&2; exit 1; }
    printf '%d\t%s\n' "$i" "$j" >> "$out"
    i=$((i + 1))
  done
done
/usr/bin/python3 - "$out" "$@" << 'EOF'
import json, statistics, sys
rows = {}
for line in open(sys.argv[1]):
    i, js = line.rstrip("\n").split("\t", 1)
    r = json.loads(js)
    rows.setdefault(int(i), []).append((r["wall_s"], r["checksum_full_m"]))
bins = sys.argv[2:]
first = statistics.median(w for w, _ in rows[0])
sums = set()
for i, b in enumerate(bins):
    m = statistics.median(w for w, _ in rows[i])
    cs = sorted({c for _, c in rows[i]})
    sums.update(cs)
    print(f"{b}: median wall {m:.5f} s over {len(rows[i])} rounds, speed-up against the first {first / m:.3f}x, checksum_full_m {' '.join(cs)}")
if len(sums) != 1:
    print("checksums differ: not the same arithmetic")
    sys.exit(1)
EOF
