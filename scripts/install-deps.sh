#!/usr/bin/env bash
# Installs the Debian packages quell needs to build and test. Idempotent: quiet and fast when
# everything is present; runs `apt-get update` only when something is missing.
# Usage: scripts/install-deps.sh [extra-package ...]
set -euo pipefail

packages=(
  cmake g++ gfortran make pkg-config
  libeigen3-dev liblapack-dev libopenblas-dev libslicot-dev
  libmatio-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libspectra-dev libsuitesparse-dev libfftw3-dev calculix-ccx gnuplot-nox
  gcc-arm-none-eabi libnewlib-arm-none-eabi valgrind chromium libfast-float-dev
  clang libclang-rt-dev ccache python3-dev python3-venv libboost-dev
  libceres-dev
  clang libclang-rt-dev ccache python3-dev python3-venv
  libsqlite3-dev libopenmpi-dev openmpi-bin
  simavr gcc-avr avr-libc qemu-system-arm
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
  "${missing[@]}" >/dev/null
