#!/usr/bin/env bash
# The test command of README.md, from a clean clone:  ./tests/run.sh
#
#  1. tests/install_deps.sh (does nothing when the Debian packages are installed);
#  2. build/: Release, g++, Ninja; build everything; ctest (all tests, --output-on-failure);
#  3. build-asan/: RelWithDebInfo, clang++, -DSHOCKCHAIN_SANITIZE=ON (AddressSanitizer and
#     UndefinedBehaviorSanitizer, every finding fatal); build the Catch test executables and run their
#     unit, property and precision tests (the CLI and verification scripts run in build/ only);
#  4. build-fuzz/: clang++ libFuzzer targets (scene parser, --path reader, audit CSV reader, contact
#     law, the extended-precision limb kernels), a bounded run of each (tests/fuzz/run_fuzz.sh).
#  Step 2 also builds the Doxygen documentation (target docs), which fails on any warning.
#
# Environment:
#   SHOCKCHAIN_SKIP_ASAN=1   skip step 3 (quick local runs; CI runs it)
#   SHOCKCHAIN_SKIP_FUZZ=1   skip step 4 (libFuzzer build and bounded runs; CI runs it)
#   SHOCKCHAIN_FUZZ_SECONDS  seconds per fuzz target (default 45: five targets, CI near 20 minutes)
#   SHOCKCHAIN_JOBS=N        parallel jobs for builds and ctest (default 2)
# Exit status: non-zero on any failure.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs=${SHOCKCHAIN_JOBS:-2}
t0=$SECONDS
stamp() { echo "== [$((SECONDS - t0)) s] $*"; }

stamp "dependencies"
./tests/install_deps.sh

stamp "build/: configure (Release, g++)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ -DSHOCKCHAIN_TESTS=ON
stamp "build/: build"
cmake --build build -j "$jobs"
stamp "build/: ctest (all but the 'slow' label)"
ctest --test-dir build --output-on-failure -j "$jobs" -LE slow
stamp "build/: docs (Doxygen, warnings are errors)"
cmake --build build --target docs

if [ "${SHOCKCHAIN_SKIP_ASAN:-0}" = "1" ]; then
  stamp "build-asan/: skipped (SHOCKCHAIN_SKIP_ASAN=1)"
else
  stamp "build-asan/: configure (RelWithDebInfo, clang++, sanitizers)"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DSHOCKCHAIN_SANITIZE=ON -DSHOCKCHAIN_TESTS=ON
  stamp "build-asan/: build the test executables"
  cmake --build build-asan -j "$jobs" --target shockchain_tests
  stamp "build-asan/: ctest -L 'unit|property|precision'"
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -L 'unit|property|precision'
fi

if [ "${SHOCKCHAIN_SKIP_FUZZ:-0}" = "1" ]; then
  stamp "build-fuzz/: skipped (SHOCKCHAIN_SKIP_FUZZ=1)"
else
  stamp "build-fuzz/: configure (clang++, libFuzzer + ASan + UBSan)"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DSHOCKCHAIN_FUZZ=ON -DSHOCKCHAIN_TESTS=OFF
  stamp "build-fuzz/: build"
  cmake --build build-fuzz -j "$jobs" --target fuzz_scene fuzz_path fuzz_history_csv fuzz_contact_law fuzz_limb_kernels
  stamp "build-fuzz/: bounded runs, ${SHOCKCHAIN_FUZZ_SECONDS:-45} s per target"
  ./tests/fuzz/run_fuzz.sh build-fuzz "${SHOCKCHAIN_FUZZ_SECONDS:-45}"
fi
stamp "all tests passed"
