#!/usr/bin/env bash
# Installs the Debian 12 packages Workability builds with, if any is missing (run as root).
# Everything comes from Debian's archive; nothing is downloaded at build time.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-random-dev libsundials-dev libnlopt-cxx-dev
  libcli11-dev libtoml11-dev libfmt-dev libnetcdf-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages and not root; run: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
