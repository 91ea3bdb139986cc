#!/usr/bin/env bash
# The default build links with no `--wrap`: the binary defines none of the __wrap___* float128 routines
# of src/shockchain/fast/f128_arith.cpp (those exist only with -DSHOCKCHAIN_FAST_F128=ON, the fast
# backend's whole-binary option), so its float128 arithmetic is libgcc's.
# Usage: no_wrap.sh <path to shockchain> <SHOCKCHAIN_FAST_F128 value>
set -uo pipefail
bin=$1 fast=$2
syms=$(nm -C "$bin" 2> /dev/null | grep -c '__wrap___' || true)
case "$fast" in
  ON | on | 1 | TRUE | true)
    [ "$syms" -gt 0 ] || { echo "FAIL: SHOCKCHAIN_FAST_F128=ON but no __wrap___ symbol in $bin"; exit 1; } ;;
  *)
    [ "$syms" -eq 0 ] || { echo "FAIL: default build, but $bin defines $syms __wrap___ symbols"; nm -C "$bin" | grep '__wrap___' | head; exit 1; } ;;
esac
echo "no_wrap: ok ($fast)"
