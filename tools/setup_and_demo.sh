#!/usr/bin/env bash
# The README's first command: install what is needed, build, and run the main job on the
# bundled model (data/elephant.off, CC0): the CLI's sphere-mesh and the add-on's headless
# session (rigged .blend, renders, glTF export), and the packages an artist installs (the
# Blender 4.2+ extension and the legacy add-on zip). Everything lands in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
# Debian's own tools only: a Python earlier on PATH (pyenv, a venv) would become the stdlib of
# Debian's Blender, which embeds the system Python and finds its prefix through PATH.
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
bash tools/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cmake --build build -j"$(nproc)" --target extension
mkdir -p out/demo
cp build/extension/sphere_meshes-*.zip out/demo/
build/spheremesh approximate data/elephant.off --spheres 45 --stats -o out/demo/elephant_45.json
build/spheremesh evaluate data/elephant.off out/demo/elephant_45.json
BLENDER_USER_SCRIPTS="$PWD/build/blender" blender -b --factory-startup --addons sphere_meshes \
  --python-exit-code 1 --python tools/addon_demo.py -- --out "$PWD/out/demo"
echo "Done: results in $PWD/out/demo/"
ls -l out/demo/
