#!/usr/bin/env bash
# The README's second command: installs what is missing, builds (the extension too) and runs
# every test through CTest: the GoogleTest suite, the real-mesh suite (meshes fetched and
# checked on first use), the CLI contract, the Python module's tests, the wheels on clean
# machines, and the add-on's headless suite in every Blender of the matrix; then the C++ unit
# tests under ASan + UBSan (build-sanitize/), and each libFuzzer target for 30 s. Ends with the list of the Blenders that ran the add-on suite.
set -euo pipefail
cd "$(dirname "$0")/.."
# Debian's own tools only: a Python earlier on PATH (pyenv, a venv) would become the stdlib of
# Debian's Blender, which embeds the system Python and finds its prefix through PATH.
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
# ccache keys on paths relative to the checkout, so that a fresh clone reuses earlier builds.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
bash tools/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cmake --build build -j"$(nproc)" --target extension
status=0
ctest --test-dir build --output-on-failure -j2 --timeout 900 || status=$?
# The sanitizer build (ASan + UBSan, about 17 times slower): the C++ unit tests but those that
# take seconds even in the Release build (the measure's and the last fit's, frame invariance on
# the elephant: hours here; the hierarchy_mesh fuzzer runs the last fit instead), and those that
# pin GCC's bits (the golden outputs; a cell quadric against the test's own sum of planes, which
# Clang rounds otherwise).
bash tools/sanitizer_build.sh spheremesh_unit_tests fuzzers
OMP_WAIT_POLICY=passive build-sanitize/tests/spheremesh_unit_tests --gtest_brief=1 \
  --gtest_filter='-GoldenOutputs.*:LeafKernels.CellQuadricIsTheWeightedSumOfItsPlanes:ApproximationError.*:LevelRefinement.*:*FrameInvariance*:BoundaryMesh.MarksTheInsideOfAHollowShellAsAnEnclosedVoid:BoundaryMesh.HausdorffToExactSurfaceWithinOneCell' \
  || status=$?
bash tools/run_fuzzers.sh 30 || status=$?
echo "Blenders that ran the add-on suite (runs per Blender, Python and NumPy):"
grep -ho "blender_scene: Blender .*" build/Testing/Temporary/LastTest.log | sort | uniq -c || echo "  none"
exit $status
