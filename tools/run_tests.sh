#!/usr/bin/env bash
# The README's second command: builds (if needed) and runs every test: the GoogleTest suite,
# the real-mesh suite (meshes fetched and checked on first use), the CLI contract and the
# add-on's headless Blender tests, all through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j2 --timeout 600
