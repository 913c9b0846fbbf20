#!/usr/bin/env bash
# Installs the Debian packages auvsim needs (build tools, libraries, NLopt for tuning, OpenMPI for
# campaigns under mpirun, Python plotting, pybind11/pytest/pandas for the Python module and its
# NLopt binding, and Clang with its sanitizer and libFuzzer runtimes for scripts/fuzz.sh).
# Safe to rerun: it installs only what is missing.
set -euo pipefail
packages=(build-essential cmake g++ libgtest-dev libgmock-dev googletest libbenchmark-dev
  libtomlplusplus-dev libeigen3-dev libcli11-dev libfmt-dev nlohmann-json3-dev libsqlite3-dev
  libnlopt-cxx-dev python3-nlopt libopenmpi-dev openmpi-bin python3-numpy python3-matplotlib python3-pil
  pybind11-dev python3-dev python3-pytest python3-pandas clang-format clang libclang-rt-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
