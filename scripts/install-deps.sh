#!/usr/bin/env bash
# Installs every Debian 12 package that cloudlayer's build, tests and demo need.
# Non-interactive and idempotent: when everything is present it only runs dpkg-query.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # rendering: VTK 9.1 and Mesa (EGL surfaceless, OSMesa, X under Xvfb)
  libvtk9-dev libosmesa6-dev libegl-dev libegl-mesa0 libgl-dev libgl1-mesa-dri
  mesa-utils xvfb xauth
  # maths and geography
  libglm-dev libgeographiclib-dev
  # command line, files, tests
  nlohmann-json3-dev libtomlplusplus-dev libgtest-dev libgmock-dev
  # sanitizers and fuzzers
  clang-14 libclang-rt-14-dev
  # report plots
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
