#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/: METAR parser, configuration files through the validation
# layer) with clang-14 and ASan + UBSan, and runs each for a bounded time on a seed corpus: the
# shipped config/ files, the bad-file corpus tests/data/ and fuzz/corpus/. A crash, a sanitizer
# report or a broken invariant fails the script; libFuzzer leaves the input in build-fuzz/artifacts/.
#   scripts/run-fuzz.sh [SECONDS_PER_TARGET]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
cxx=${CLOUDLAYER_FUZZ_CXX:-clang++-14}
jobs=$(nproc)
out=build-fuzz

command -v "$cxx" >/dev/null || { echo "run-fuzz: $cxx not found (scripts/install-deps.sh installs clang-14)" >&2; exit 1; }
echo "== fuzz build ($cxx, -fsanitize=fuzzer,address,undefined)"
cmake -S fuzz -B "$out" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCLOUDLAYER_FUZZ=ON >/dev/null
cmake --build "$out" -j "$jobs"

# Seeds: read-only copies, so that what the fuzzer finds goes into the work corpus only.
rm -rf "$out/seeds" "$out/artifacts"
mkdir -p "$out/seeds/metar" "$out/seeds/weather_file" "$out/artifacts" \
  "$out/corpus/metar" "$out/corpus/weather_file"
cp fuzz/corpus/metar/* "$out/seeds/metar/"
cp config/weather/*.toml tests/data/bad_config/*.toml "$out/seeds/weather_file/"
for f in config/scenes/*.toml config/paths/*.toml; do
  [[ -e "$f" ]] && cp "$f" "$out/seeds/weather_file/"
done
# The METARs of the shipped weather files seed the METAR target too.
grep -ho '^metar = "[^"]*"' config/weather/*.toml | sed 's/^metar = "\(.*\)"$/\1/' |
  while IFS= read -r report; do
    printf '%s' "$report" > "$out/seeds/metar/shipped_$(printf '%s' "$report" | md5sum | cut -c1-12).txt"
  done

run() {
  local target=$1 dict=$2
  echo "== fuzz $target: ${seconds} s"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "./$out/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
    -dict="fuzz/$dict" -artifact_prefix="$out/artifacts/$target-" -print_final_stats=1 \
    "$out/corpus/${target#fuzz_}" "$out/seeds/${target#fuzz_}" 2>&1 | tail -n 12
  return "${PIPESTATUS[0]}"
}
run fuzz_metar metar.dict
run fuzz_weather_file toml.dict
echo "run-fuzz: no crash in ${seconds} s per target"
