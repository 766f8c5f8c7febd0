#!/usr/bin/env bash
# Installs the Debian packages smcverify builds, runs and tests with. Idempotent and non-interactive:
# packages already present are skipped without touching apt.
set -euo pipefail
packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libboost-dev libcgal-dev libgmp-dev libmpfr-dev coinor-libipopt-dev
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  libnlopt-cxx-dev libyaml-cpp-dev libcli11-dev libfmt-dev libtbb-dev
  nlohmann-json3-dev gnuplot-nox libalglib-dev libslicot-dev libsdp-dev libmuparser-dev
  clang libclang-rt-14-dev util-linux libomp-dev python3 python3-numpy python3-jsonschema python3-yaml chromium libopenmpi-dev openmpi-bin libxsimd-dev strace
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps.sh: all ${#packages[@]} packages present"
else
  echo "deps.sh: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# --browser: also the browser test's one npm package (playwright-core, pinned in its lock file; it
# drives Debian's chromium and downloads no browser) into tests/browser/node_modules, which git
# ignores. Node.js 20 and npm come with the machine. Only the test suite needs it.
if [ "${1:-}" = "--browser" ]; then
  browser_dir="$(dirname "$0")/../tests/browser"
  if [ ! -d "$browser_dir/node_modules/playwright-core" ]; then
    command -v npm >/dev/null || { echo "deps.sh: npm (Node.js >= 20) is needed for the browser test" >&2; exit 1; }
    echo "deps.sh: npm ci in tests/browser"
    npm ci --prefix "$browser_dir" --no-audit --no-fund --loglevel=error
  fi
fi
