#!/usr/bin/env bash
# Installs the Debian packages the pipeline builds against (see README.md).
# Idempotent: when everything is installed it runs one dpkg-query and exits.
set -euo pipefail

PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev libceres-dev libnlopt-cxx-dev libslicot-dev libboost-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libosmesa6-dev libfreetype-dev fonts-dejavu-core libpng-dev libgtest-dev
  openmpi-bin libopenmpi-dev
  ninja-build nettle-dev
  libgraphviz-dev
  # The Python module smc_depth (python/, issue 23): pybind11 and Python's headers to build it,
  # NumPy to use it, pytest and the notebook's kernel, nbconvert and matplotlib to test it,
  # SciPy for the solve_ivp baseline of make bench, pandas for the members as a DataFrame.
  pybind11-dev python3-dev python3-numpy python3-pytest
  jupyter-nbconvert python3-ipykernel python3-matplotlib python3-scipy python3-pandas
)

# One dpkg-query for all packages; a package it does not know is missing too.
declare -A status=()
while read -r name state; do
  status[${name%%:*}]=$state
done < <(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${PACKAGES[@]}" 2>/dev/null || true)
missing=()
for p in "${PACKAGES[@]}"; do
  [ "${status[$p]:-}" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=sudo
  else
    echo "setup: these packages are missing and this user is not root: ${missing[*]}" >&2
    echo "setup: run as root (or with sudo):  apt-get update && apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
