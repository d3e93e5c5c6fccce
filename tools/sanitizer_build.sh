#!/usr/bin/env bash
# Configures and builds build-sanitize/: the engine, the CLI, the C++ suites and the libFuzzer
# targets of fuzz/, all with Clang, AddressSanitizer and UndefinedBehaviorSanitizer (no Python
# module, wheels or benchmarks). Usage: tools/sanitizer_build.sh [TARGET...] (default: all).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSPHEREMESH_BUILD_FUZZERS=ON -DSPHEREMESH_BUILD_PYTHON=OFF -DSPHEREMESH_BUILD_WHEELS=OFF \
  -DSPHEREMESH_BUILD_BENCHMARKS=OFF >/dev/null
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build build-sanitize -j"$(nproc)" "${targets[@]}" >/dev/null
