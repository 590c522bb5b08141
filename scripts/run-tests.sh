#!/usr/bin/env bash
# Installs what is missing (Debian 12), builds, and runs the whole test suite: every CTest tier
# (unit, gl, slow), the sanitizer build (ASan + UBSan) of the unit and gl tests, and the smoke
# benchmark, and the fuzz targets (libFuzzer, clang-14) for CLOUDLAYER_FUZZ_SECONDS each (default
# 60). CLOUDLAYER_WERROR=ON (as .ci/run sets) turns warnings into errors.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
jobs=$(nproc)
werror=${CLOUDLAYER_WERROR:-OFF}

echo "== build (RelWithDebInfo, CLOUDLAYER_WERROR=$werror)"
cmake -S . -B build -G Ninja -DCLOUDLAYER_WERROR="$werror"
cmake --build build -j "$jobs"

echo "== tests: all tiers"
ctest --test-dir build --output-on-failure -j "$jobs" | tee build/ctest-all.log

echo "== sanitizer build (ASan + UBSan): unit and gl tests"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCLOUDLAYER_SANITIZE=ON \
  -DCLOUDLAYER_WERROR="$werror"
cmake --build build-asan -j "$jobs"
ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit | tee build-asan/ctest-asan-unit.log
# Leak checking is off for the GL tests only: Mesa's drivers (libOSMesa, and llvmpipe code that
# is unloaded at exit, so LSan cannot name it for a suppression) leak a few hundred bytes per
# process. Memory errors and undefined behaviour are still caught there.
ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-asan --output-on-failure -j "$jobs" -L gl -LE slow \
  | tee build-asan/ctest-asan-gl.log

echo "== fuzzing (libFuzzer, clang-14, ASan + UBSan): METAR reports, configuration files"
mkdir -p build-fuzz
./scripts/run-fuzz.sh "${CLOUDLAYER_FUZZ_SECONDS:-60}" | tee build-fuzz/run-fuzz.log

echo "== smoke benchmark"
./build/sim_demo/sim_demo bench --suite smoke --out build/bench-smoke

echo "== summary"
echo "all tiers:  $(grep -E 'tests passed' build/ctest-all.log)"
echo "sanitizers, unit: $(grep -E 'tests passed' build-asan/ctest-asan-unit.log)"
echo "sanitizers, gl:   $(grep -E 'tests passed' build-asan/ctest-asan-gl.log)"
echo "fuzzing:          $(tail -n 1 build-fuzz/run-fuzz.log)"
