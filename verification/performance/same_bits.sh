#!/usr/bin/env bash
# Two shockchain binaries (e.g. a -DSHOCKCHAIN_NATIVE=ON and an OFF build) give the same bits: the paper
# scene's CSV outputs byte for byte, its summary.json apart from timing and version fields, and the
# bench checksums of both cases in double and float128.
# Usage: same_bits.sh BIN_A BIN_B
#   e.g. cmake -S . -B build-portable -G Ninja -DSHOCKCHAIN_NATIVE=OFF -DSHOCKCHAIN_TESTS=OFF &&
#        ninja -C build-portable shockchain && verification/performance/same_bits.sh build/shockchain build-portable/shockchain
set -euo pipefail
a=$1 b=$2
here=$(cd "$(dirname "$0")" && pwd)
scene=$here/../../paper_figures/scenes/paper2011.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
"$a" run "$scene" --out "$work/a" > /dev/null 2>&1
"$b" run "$scene" --out "$work/b" > /dev/null 2>&1
for f in series.csv particles.csv contacts.csv; do
  if cmp -s "$work/a/$f" "$work/b/$f"; then echo "same bits: paper scene $f"; else echo "DIFFER: paper scene $f"; fails=1; fi
done
strip() { grep -v -E '"(wall_time_s|contact_steps_per_s|particle_steps_per_s|shockchain_version)"' "$1"; }
if diff <(strip "$work/a/summary.json") <(strip "$work/b/summary.json") > /dev/null; then
  echo "same numbers: paper scene summary.json (timing and version fields left out)"
else echo "DIFFER: paper scene summary.json"; fails=1; fi
sum() { "$1" bench --json --repeat 1 "${@:2}" | /usr/bin/python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["checksum_m"]))'; }
for p in double float128; do
  for c in "--case hertz-chain --n 1000 --steps 20000" "--case paper --n 100 --steps 20000"; do
    # shellcheck disable=SC2086
    x=$(sum "$a" $c --precision $p); y=$(sum "$b" $c --precision $p)
    if [ "$x" = "$y" ]; then echo "same bits: bench $c --precision $p (checksum $x)"; else echo "DIFFER: bench $c --precision $p: $x vs $y"; fails=1; fi
  done
done
exit $fails
