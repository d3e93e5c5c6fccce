#!/usr/bin/env bash
# Installs the Debian 12 packages the build, the tests and the add-on need (run as root).
set -euo pipefail
PACKAGES=(
  cmake g++ make ccache
  libeigen3-dev libopenmesh-dev nlohmann-json3-dev libsuitesparse-dev
  pybind11-dev python3-dev python3-numpy
  libgtest-dev googletest
  libmeshoptimizer-dev            # benchmarks only: the meshoptimizer baseline
  blender                         # Debian's Blender 3.4, for the add-on and its tests
  xvfb xauth                      # panel screenshots in a real window
)
missing=()
for package in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all packages present"
  exit 0
fi
echo "install_dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
