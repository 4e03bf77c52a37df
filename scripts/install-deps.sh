#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages mnemo needs to build and test; does nothing when all are
# present. Runs as root on a fresh Debian 12 machine (sudo is used when not root and available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbdd-dev           # BuDDy: the BDD package of the GR(1) engine
  libcli11-dev         # command line
  nlohmann-json3-dev   # JSON controllers, regions, traces
  libfmt-dev           # formatting
  libgtest-dev libgmock-dev  # GoogleTest / CTest
  libbenchmark-dev     # Google Benchmark (bench/)
  libboost-dev         # Boost.Geometry (maps)
  time                 # /usr/bin/time for peak memory in bench/
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
