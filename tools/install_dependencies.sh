#!/usr/bin/env bash
# Installs what the build, the tests and the add-on need (run as root on Debian 12): Debian's
# packages, then the PyPI tools of the build and the official Blenders (cached venvs), the Debian
# sources the wheels are built from, and the Debian roots of the test matrix (debootstrap). Each
# step is skipped when what it makes is there already, so a second run costs a few seconds and
# needs no network.
set -euo pipefail
cd "$(dirname "$0")/.."
PACKAGES=(
  cmake g++ make ccache
  libeigen3-dev libopenmesh-dev nlohmann-json3-dev libsuitesparse-dev
  python3-dev python3-numpy python3.11-venv
  python3-pytest                  # the add-on's Blender-free tests (tests/addon_core/)
  libgtest-dev googletest
  libmeshoptimizer-dev            # benchmarks only: the meshoptimizer baseline
  clang libclang-rt-14-dev libomp-14-dev  # the sanitizer build and libFuzzer targets (tools/run_fuzzers.sh)
  blender                         # Debian's Blender 3.4, for the legacy add-on and its tests
  xvfb xauth                      # panel screenshots in a real window
  debootstrap                     # the Debian 13 and clean roots of the test matrix
)
missing=()
for package in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_dependencies: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# pybind11, auditwheel and patchelf for the wheels; the official Blenders as bpy modules.
bash tools/cached_venv.sh $(cat tools/build_requirements.txt) >/dev/null
grep -E '^bpy==' tools/official_blenders.txt | while read -r blender; do
  bash tools/cached_venv.sh "$blender" </dev/null >/dev/null
done
# The sources of what the portable wheel build links in (SuiteSparse, Eigen, LLVM's OpenMP).
bash tools/fetch_debian_sources.sh >/dev/null
grep -vE '^(#|$)' tools/debian_roots.txt | while read -r root _; do
  bash tools/debian_root.sh "$root" </dev/null >/dev/null
done
echo "install_dependencies: Debian packages, build tools, official Blenders, sources and Debian roots ready"
