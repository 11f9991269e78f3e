#!/usr/bin/env bash
# Installs tumbledock's build, test and plotting dependencies from Debian 12's archive.
# Idempotent: packages already present are not reinstalled, and apt-get update runs only
# when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev liblapacke-dev liblapack-dev libblas-dev gfortran
  libnlopt-cxx-dev libceres-dev
  nlohmann-json3-dev libvalijson-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libslicot-dev librandom123-dev libboost-dev libopenturns-dev
  libopenmpi-dev openmpi-bin
  gnuplot-nox python3 python3-jsonschema
)
# The HTML report check needs a browser; it is only required for the tests.
if [[ "${1:-}" == "--with-browser" ]]; then packages+=(chromium); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
