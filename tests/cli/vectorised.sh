#!/usr/bin/env bash
# The chain kernel for double is vectorised in this build: the out-of-line loops general_law_lanes()
# and elastic_lanes() (src/shockchain/chain.hpp) contain packed square roots (vsqrtpd), not scalar ones
# only. g++ 12 vectorises them only in the form they are written in (docs/PERFORMANCE.md: inlined, or
# with the comparisons named first, it threads branches back into the loop, and the paper bench gets
# 1.5x slower with the same bits), and no bit-level test can see that, hence this check on the machine
# code. g++ 12 vectorises them for AVX-512 targets (masked operations), and for AVX and AVX2 targets
# with -fno-trapping-math, which CMakeLists.txt sets where the target has AVX; so the check applies to
# a build that uses AVX registers (ymm or zmm) at all: the default -march=native build on an AVX or
# AVX-512 machine, or one with -march=haswell and the like. A portable (SSE2) build keeps them scalar.
# Usage: vectorised.sh <path to shockchain> <CMAKE_CXX_COMPILER_ID> <CMAKE_BUILD_TYPE>
# Exits 77 (skipped) for another compiler than g++, an unoptimised or a non-AVX build, or without
# objdump.
set -uo pipefail
bin=$1 compiler=$2 build_type=$3
if [ "$compiler" != "GNU" ] || { [ "$build_type" != "Release" ] && [ "$build_type" != "RelWithDebInfo" ]; }; then
  echo "skipped: the check is for an optimised g++ build (this one: $compiler, ${build_type:-no build type})"
  exit 77
fi
command -v objdump > /dev/null || { echo "skipped: no objdump"; exit 77; }
fails=0
checks=0
asm=$(mktemp)
trap 'rm -f "$asm"' EXIT
objdump -d --no-show-raw-insn -C "$bin" > "$asm"
grep -qE '%[yz]mm' "$asm" || { echo "skipped: not an AVX build (no ymm or zmm register in $bin)"; exit 77; }
# Each instantiation the chain uses: <Monitor, Adhesion, double>.
for fn in general_law_lanes elastic_lanes; do
  for targs in "false, true" "false, false" "true, true" "true, false"; do
    checks=$((checks + 1))
    sig="shockchain::detail::$fn<$targs, double>"
    body=$(awk -v s="$sig(" '/^[0-9a-f]+ </ && index($0, s) && /:$/ { on = 1; next } on && /^$/ { exit } on' "$asm")
    if [ -z "$body" ]; then
      echo "FAIL: $sig not found in $bin (inlined, renamed or not instantiated)"
      fails=$((fails + 1))
    elif ! grep -qE '\bv?sqrtpd\b' <<< "$body"; then
      echo "FAIL: $sig has no packed square root: not vectorised ($(grep -cE '\bv?sqrtsd\b' <<< "$body") scalar ones)"
      fails=$((fails + 1))
    fi
  done
done
echo "$checks checks, $fails failures"
[ "$fails" -eq 0 ]
