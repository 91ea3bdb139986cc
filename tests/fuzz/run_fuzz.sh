#!/usr/bin/env bash
# Bounded libFuzzer runs of every target (issue 9): run_fuzz.sh BUILD_DIR [SECONDS_PER_TARGET]
# Seeds: the paper scenes (scene parser), the golden reference CSVs (audit reader), small paths,
# random operand bytes for each function of the limb kernels.
# A crash leaves its input as crash-* in the work folder and fails this script: add that input to
# tests/fuzz/regressions/<target>/ and it is replayed on every run.
set -euo pipefail
build=$(cd "$1" && pwd)
secs=${2:-60}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work"/{scene,path,csv,law,limbs}
cp "$root"/paper_figures/scenes/*.toml "$work/scene/" 2>/dev/null || true
i=0; for f in "$root"/verification/reference/data/*.csv; do [ $i -lt 6 ] || break; head -c 4000 "$f" > "$work/csv/$i.csv"; i=$((i+1)); done
printf '0,1e-7,2e-7,1e-6,0.9e-6' > "$work/path/seed1"
head -c 256 /dev/urandom > "$work/law/seed1"
for op in 0 1 2 3 4 5; do { printf "\\x0$op"; head -c 48 /dev/urandom; } > "$work/limbs/seed$op"; done
status=0
run() {
  local target=$1 corpus=$2
  local reg="$here/regressions/$target"
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg" 2>/dev/null)" ]; then
    "$build/tests/fuzz/$target" "$reg"/* > "$work/$target.replay.log" 2>&1 || { echo "FAIL: $target regression replay"; tail -20 "$work/$target.replay.log"; status=1; }
  fi
  if (cd "$work" && "$build/tests/fuzz/$target" -max_total_time="$secs" -print_final_stats=0 "$corpus" > "$work/$target.log" 2>&1); then
    echo "fuzz $target: ${secs}s, $(ls "$work/$corpus" | wc -l) corpus files, no crash"
  else
    echo "FAIL: $target crashed:"; tail -30 "$work/$target.log"; ls "$work"/crash-* 2>/dev/null; status=1
  fi
}
run fuzz_scene scene
run fuzz_path path
run fuzz_history_csv csv
run fuzz_contact_law law
run fuzz_limb_kernels limbs
exit $status
