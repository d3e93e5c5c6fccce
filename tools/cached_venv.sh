#!/usr/bin/env bash
# Prints the path of a Python 3.11 virtual environment (Debian's /usr/bin/python3.11) holding
# the given PyPI requirements, making it on first use. Wheels and venvs are cached outside the
# clone (~/.cache/spheremesh/venvs), keyed by the requirements. With --offline it only looks.
#   tools/cached_venv.sh bpy==4.5.18                     the official Blender 4.5.18 as a module
#   tools/cached_venv.sh $(cat tools/build_requirements.txt)
set -euo pipefail
source "$(dirname "$0")/cached_folder.sh"
cache=${SPHEREMESH_VENV_CACHE:-$HOME/.cache/spheremesh/venvs}

make_venv() {
  local venv=$1
  shift
  mkdir -p "$cache/wheels"
  /usr/bin/python3.11 -m venv "$venv"
  "$venv/bin/python" -m pip download -q -d "$cache/wheels" "$@" 2>&1 | grep -v "is ignored: it is neither" >&2 || true
  "$venv/bin/python" -m pip install -q --no-index --find-links "$cache/wheels" "$@" >&2
  # Only `bin/python -m ...` is used: it finds its venv from where it lies, so renaming is safe.
}

key=$(printf '%s\n' "$@" | sort | sha256sum | cut -c1-12)
cached_folder "$cache/$(printf "%s" "$1" | sed "s/==/-/; s/[^A-Za-z0-9.-]/_/g")-$key" "venv with $*" make_venv "$@"
