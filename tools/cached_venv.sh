#!/usr/bin/env bash
# Prints the path of a Python 3.11 virtual environment (Debian's /usr/bin/python3.11) holding
# the given PyPI requirements, making it on first use. Wheels and venvs are cached outside the
# clone (~/.cache/spheremesh/venvs), keyed by the requirements; a venv is made in a scratch
# folder and renamed into place only once every install succeeded. With --offline it only
# looks: the build uses that, so that it never reaches the network.
#   tools/cached_venv.sh bpy==4.5.18                     the official Blender 4.5.18 as a module
#   tools/cached_venv.sh $(cat tools/build_requirements.txt)
set -euo pipefail
offline=false
if [ "${1:-}" = --offline ]; then
  offline=true
  shift
fi
cache=${SPHEREMESH_VENV_CACHE:-$HOME/.cache/spheremesh/venvs}
key=$(printf '%s\n' "$@" | sort | sha256sum | cut -c1-12)
venv="$cache/$(printf "%s" "$1" | sed "s/==/-/; s/[^A-Za-z0-9.-]/_/g")-$key"
if [ -f "$venv/complete" ]; then
  echo "$venv"
  exit 0
fi
if $offline; then
  echo "cached_venv: no venv with $* yet: run tools/install_dependencies.sh" >&2
  exit 1
fi
mkdir -p "$cache/wheels"
scratch=$(mktemp -d "$cache/.making-XXXXXX")
trap 'rm -rf "$scratch"' EXIT
echo "cached_venv: installing $* in $venv" >&2
/usr/bin/python3.11 -m venv "$scratch"
"$scratch/bin/python" -m pip download -q -d "$cache/wheels" "$@" 2>&1 | grep -v "is ignored: it is neither" >&2 || true
"$scratch/bin/python" -m pip install -q --no-index --find-links "$cache/wheels" "$@" >&2
# Only `bin/python -m ...` is used: it finds its venv from where it lies, so renaming is safe.
touch "$scratch/complete"
mv "$scratch" "$venv"
trap - EXIT
echo "$venv"
