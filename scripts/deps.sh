#!/usr/bin/env bash
# Installs the Debian packages smcverify builds and runs with. Idempotent and non-interactive:
# packages already present are skipped without touching apt.
set -euo pipefail
packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libboost-dev libcgal-dev libgmp-dev libmpfr-dev coinor-libipopt-dev
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  libnlopt-cxx-dev libyaml-cpp-dev libcli11-dev libfmt-dev libtbb-dev
  nlohmann-json3-dev gnuplot-nox libalglib-dev libslicot-dev libsdp-dev
  clang libclang-rt-14-dev libomp-dev python3
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps.sh: all ${#packages[@]} packages present"
  exit 0
fi
echo "deps.sh: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
