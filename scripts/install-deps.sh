#!/usr/bin/env bash
# Installs every Debian 12 package that cloudlayer's build, tests and demo need.
# Non-interactive and idempotent: when everything is present it only runs dpkg-query.
set -euo pipefail

PACKAGES=(
  # toolchain (g++ brings libasan8 and libubsan1 for the sanitizer build)
  build-essential cmake ninja-build pkg-config git
  # fuzz targets (scripts/run-fuzz.sh): clang-14 and its libFuzzer/sanitizer runtimes
  clang-14 libclang-rt-14-dev
  # rendering: VTK 9.1 (an X/GLX build with GLEW) and Mesa: EGL surfaceless, OSMesa, X/Xvfb
  libvtk9-dev libglew-dev libgl-dev libegl-dev libx11-dev libosmesa6-dev
  libosmesa6 libegl-mesa0 libglx-mesa0 libgl1-mesa-dri xvfb xauth
  # maths, geography, astronomy (ERFA: sun and moon ephemeris)
  libglm-dev libgeographiclib-dev liberfa-dev
  # JSON output, configuration files (TOML), tests
  nlohmann-json3-dev libtomlplusplus-dev libgtest-dev
  # report plots (Debian's /usr/bin/python3)
  python3 python3-matplotlib
)

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
