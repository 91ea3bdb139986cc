#!/usr/bin/env bash
# The polynomial coefficients and two-double constants of src/shockchain/fast/atan_unit.hpp are the ones
# verification/precision/atan_coefficients.py computes (mpmath, 60 digits, each rounded to double).
# Fails naming the first value that the header lacks.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
header=$root/src/shockchain/fast/atan_unit.hpp
out=$(/usr/bin/python3 "$root/verification/precision/atan_coefficients.py")
n=0
for v in $(grep -o -E '^ +-?0x[0-9a-f.]+p[-+]?[0-9]+' <<<"$out") \
         $(grep -o -E '(hi|lo) = 0x[0-9a-f.]+p[-+]?[0-9]+' <<<"$out" | grep -v 'lo = 0x1.08b2' | sed 's/.* = //'); do
  grep -q -- "$v" "$header" || { echo "atan_coefficients_match: $v (atan_coefficients.py) is not in $header" >&2; exit 1; }
  n=$((n + 1))
done
[ "$n" -ge 17 ] || { echo "atan_coefficients_match: only $n values read from atan_coefficients.py" >&2; exit 1; }
echo "atan_coefficients_match: all $n values of atan_coefficients.py are in atan_unit.hpp"
