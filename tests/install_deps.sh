#!/usr/bin/env bash
# Install the Debian packages shockchain builds, tests and documents with. Idempotent: when every package
# is installed it does nothing (no apt-get update, no root needed); otherwise, as root, it updates the
# package lists once and installs only the missing ones.
set -euo pipefail

packages=(
  cmake ninja-build g++ clang libclang-rt-14-dev
  libeigen3-dev libboost-dev libgsl-dev catch2 libcli11-dev libtomlplusplus-dev
  doxygen texlive-binaries python3-matplotlib python3-numpy python3-scipy
  pybind11-dev python3-dev python3-pytest python3-mpmath python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2> /dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages are installed"
  exit 0
fi

echo "install_deps: missing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps: run as root to install them (e.g. sudo $0)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"
