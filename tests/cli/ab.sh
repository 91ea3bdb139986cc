#!/usr/bin/env bash
# verification/performance/ab.sh (the A/Bs of docs/PERFORMANCE.md) passes an A/A, fails on other bits.
# With the same binary twice it reports one checksum and a speed-up for each binary, and exits 0; with a
# "binary" that runs other arithmetic (a wrapper that turns adhesion off) it says the checksums differ
# and exits 1; a bad ROUNDS exits 2 naming the value.
# Usage: ab.sh <path to shockchain>
set -uo pipefail
bin=$1
ab=$(cd "$(dirname "$0")/../../verification/performance" && pwd)/ab.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
args="--case paper --n 20 --steps 200"

out=$("$ab" 2 "$args" "$bin" "$bin") || fail "same binary twice: exit $? ($out)"
[ "$(grep -c "over 2 rounds, speed-up against the first" <<< "$out")" -eq 2 ] || fail "two result lines expected: $out"
grep -q "checksums differ" <<< "$out" && fail "same binary, yet checksums differ: $out"

printf '#!/usr/bin/env bash\nexec "%s" "$@" --set adhesion.enabled=false\n' "$bin" > "$work/other"
chmod +x "$work/other"
out=$("$ab" 1 "$args" "$bin" "$work/other")
rc=$?
[ "$rc" -eq 1 ] || fail "other arithmetic: exit $rc, expected 1 ($out)"
grep -q "checksums differ" <<< "$out" || fail "other arithmetic not reported: $out"

err=$("$ab" 0 "$args" "$bin" "$bin" 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "ROUNDS = 0: exit $rc, expected 2"
grep -q "ROUNDS = '0'" <<< "$err" || fail "ROUNDS = 0 not named: $err"
for bad in 00 x 1.5; do
  "$ab" "$bad" "$args" "$bin" "$bin" > /dev/null 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "ROUNDS = $bad: exit $rc, expected 2"
done

[ "$fails" -eq 0 ] && echo "ab.sh: all checks passed"
[ "$fails" -eq 0 ]
