#!/usr/bin/env bash
# The float128 arithmetic of the built binary is ours (src/shockchain/fast/f128_arith.cpp, SHOCKCHAIN_FAST_F128):
# the linker's --wrap sends the compilers' calls of libgcc's __addtf3, __subtf3, __multf3 and the
# comparisons to __wrap___*, which hand only the cases outside their fast path to libgcc. The results
# are the same bits either way (tests/fast/test_f128_arith.cpp), so no result can show whether the wrapping
# is in effect; this checks the machine code: the float128 contact law (update<..., float128>) calls
# __wrap___multf3 and __wrap___addtf3, and no code outside the __wrap___ functions calls libgcc's
# routines directly.
# Usage: f128_wrapped.sh <path to shockchain>. Exits 77 (skipped) without objdump.
set -uo pipefail
bin=$1
command -v objdump > /dev/null || { echo "skipped: no objdump"; exit 77; }
asm=$(mktemp)
trap 'rm -f "$asm"' EXIT
objdump -d --no-show-raw-insn -C "$bin" > "$asm"
fails=0
# The float128 law, each instantiation: its body calls the wrapped routines.
law=$(awk '/^[0-9a-f]+ </ && /:$/ { on = index($0, "shockchain::update<") && index($0, "float128_backend") ; next } on' "$asm")
for fn in __wrap___multf3 __wrap___addtf3; do
  if grep -q "call.*<$fn>" <<< "$law"; then echo "ok: the float128 contact law calls $fn"
  else echo "FAIL: the float128 contact law does not call $fn"; fails=$((fails + 1)); fi
done
# Direct calls of libgcc's routines, outside the __wrap___ functions (which delegate to them).
direct=$(awk '/^[0-9a-f]+ </ && /:$/ { fn = $0; on = !index($0, "<__wrap___"); next }
              on && /call.*<__(add|sub|mul)tf3(@plt)?>|call.*<__(eq|ne|lt|le|gt|ge)tf2(@plt)?>/ { print substr(fn, 1, 100) " ... " $0 }' "$asm")
if [ -n "$direct" ]; then
  echo "FAIL: libgcc's float128 routines called directly:"; head -5 <<< "$direct"; fails=$((fails + 1))
else
  echo "ok: no direct call of libgcc's __addtf3, __subtf3, __multf3 or comparisons outside __wrap___*"
fi
[ "$fails" -eq 0 ]
