#!/usr/bin/env bash
# Installs what is missing (Debian 12), builds, and runs the main job: `sim_demo run` on the
# default scene (config/scenes/fair_weather_flyby.toml), headless, into out/fair_weather_flyby
# (PNG frames, frames.csv, summary.json, report.md).
# Extra arguments go to sim_demo run (e.g. --backend osmesa, --size 640x360).
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
cmake -S . -B build -G Ninja
cmake --build build -j "$(nproc)"
./build/sim_demo/sim_demo run "$@"
