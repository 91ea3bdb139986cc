#!/usr/bin/env bash
# Bounded libFuzzer runs of every target with fresh random seeds (the --full tier of tests/run.sh):
#   run_fuzz.sh BUILD_DIR [SECONDS_PER_TARGET]
# Each starts from a copy of the committed corpus tests/fuzz/corpus/<target>/ (which the quick tier
# replays deterministically). A crash leaves its input as crash-* in the work folder and fails this
# script: add that input to tests/fuzz/regressions/<target>/ and every tier replays it.
# To refresh the committed corpus after a change of a target: run with FUZZ_KEEP_CORPUS=1, which merges
# (libFuzzer -merge=1, coverage-minimal) the grown corpus back into tests/fuzz/corpus/<target>/.
set -euo pipefail
build=$(cd "$1" && pwd)
secs=${2:-60}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for t in fuzz_scene fuzz_path fuzz_history_csv fuzz_contact_law; do
  mkdir -p "$work/$t"
  cp "$here/corpus/$t"/* "$work/$t/"
done
status=0
run() {
  local target=$1 corpus=$2
  local reg="$here/regressions/$target"
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg" 2>/dev/null)" ]; then
    "$build/tests/fuzz/$target" "$reg"/* > "$work/$target.replay.log" 2>&1 || { echo "FAIL: $target regression replay"; tail -20 "$work/$target.replay.log"; status=1; }
  fi
  if (cd "$work" && "$build/tests/fuzz/$target" -max_total_time="$secs" -print_final_stats=0 "$corpus" > "$work/$target.log" 2>&1); then
    echo "fuzz $target: ${secs}s, $(ls "$work/$corpus" | wc -l) corpus files, no crash"
    if [ "${FUZZ_KEEP_CORPUS:-0}" = 1 ]; then
      mkdir -p "$work/$target.min"
      "$build/tests/fuzz/$target" -merge=1 "$work/$target.min" "$work/$corpus" > /dev/null 2>&1
      rm -rf "$here/corpus/$target" && mkdir -p "$here/corpus/$target" && cp "$work/$target.min"/* "$here/corpus/$target/"
      echo "fuzz $target: corpus kept, $(ls "$here/corpus/$target" | wc -l) files"
    fi
  else
    echo "FAIL: $target crashed:"; tail -30 "$work/$target.log"; ls "$work"/crash-* 2>/dev/null; status=1
  fi
}
for t in fuzz_scene fuzz_path fuzz_history_csv fuzz_contact_law; do run $t $t; done
exit $status
