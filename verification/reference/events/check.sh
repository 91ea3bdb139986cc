#!/usr/bin/env bash
# ctest check of the golden trajectories of the events integrator: rebuild them (generate.sh) and compare
# with the committed files. Usage: check.sh path/to/events_run [--paper]
# The pair is always rebuilt (~1 s); with --paper also the paper scene (30 to 60 min on the 2-core machine,
# ctest label `manual`).
# Pass criterion: the same sample times, and every force within 1e-30 max|F| of the committed value.
# The files are converged to ~1e-21 (N steps x rel_tolerance 1e-25, docs/events.md); a rebuild by the same
# code differs only by rounding (mp50: eps = 1.1e-50, amplified by the steps to < 1e-40), so 1e-30 is a
# change detector: any change of the method, the law or the scene beyond rounding fails it.
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "${2:-}" = "--paper" ]; then
  "$here/generate.sh" "$bin" "$work"
  files="pair_impact_mp50.csv paper_15us_mp50.csv"
else
  "$here/generate.sh" "$bin" "$work" --pair-only
  files="pair_impact_mp50.csv"
fi
for f in $files; do
  /usr/bin/python3 - "$here/$f" "$work/$f" <<'PY'
import sys
from decimal import Decimal, getcontext
getcontext().prec = 60
def load(p):
    rows = [l.split(",") for l in open(p) if not l.startswith("#")]
    return rows[0], [[Decimal(x) for x in r] for r in rows[1:]]
ha, a = load(sys.argv[1]); hb, b = load(sys.argv[2])
assert ha == hb, f"columns differ: {ha} vs {hb}"
assert len(a) == len(b), f"{len(a)} vs {len(b)} samples"
nf = sum(1 for c in ha if c.startswith("f"))
scale = max(abs(x) for r in a for x in r[1:1 + nf])
worst = Decimal(0)
for ra, rb in zip(a, b):
    assert ra[0] == rb[0], f"sample times differ: {ra[0]} vs {rb[0]}"
    worst = max(worst, max(abs(x - y) for x, y in zip(ra[1:1 + nf], rb[1:1 + nf])) / scale)
print(f"{sys.argv[1].rsplit('/', 1)[-1]}: {len(a)} samples, largest force difference {float(worst):.3e} max|F|")
sys.exit(0 if worst <= Decimal("1e-30") else 1)
PY
done
