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
  # The Python module (python/), its tests and example (docs/python.md) and the HDF5 export.
  pybind11-dev python3-dev python3-numpy python3-pytest libhdf5-dev python3-h5py
  python3-scipy python3-matplotlib
)
# Only the tests need these: --with-browser a browser for the HTML report check; --with-fuzz
# for the fuzz job (scripts/fuzz.sh) clang with libFuzzer and its sanitizer runtimes
# (libclang-rt-14-dev is only a recommendation of clang), OpenMP for clang (libomp) and
# llvm-symbolizer (llvm-14) for readable stacks in its reports.
for option in "$@"; do
  case "$option" in
    --with-browser) packages+=(chromium) ;;
    --with-fuzz) packages+=(clang libclang-rt-14-dev libomp-dev llvm-14) ;;
    *) echo "install-deps: unknown option $option" >&2; exit 2 ;;
  esac
done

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
