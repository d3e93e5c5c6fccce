#!/usr/bin/env bash
# Prints the path of the Debian root NAME of tools/debian_roots.txt (debootstrap minbase with
# that line's packages), making it on first use. Roots are cached outside the clone, keyed by
# suite and packages, and made in a scratch folder renamed into place only when complete, so a
# cut-short run leaves none behind. With --offline it only looks (the build uses that).
#   tools/debian_root.sh blender13
# Needs root and debootstrap.
set -euo pipefail
offline=false
if [ "${1:-}" = --offline ]; then
  offline=true
  shift
fi
name=$1
read -r _ suite packages < <(grep -E "^$name " "$(dirname "$0")/debian_roots.txt") || {
  echo "debian_root: no root '$name' in tools/debian_roots.txt" >&2
  exit 2
}
packages=$(printf '%s\n' $packages | sort -u | paste -sd, -)
key=$(printf '%s %s' "$suite" "$packages" | sha256sum | cut -c1-12)
cache=${SPHEREMESH_ROOT_CACHE:-$HOME/.cache/spheremesh/roots}
root="$cache/$suite-$key"
if [ -f "$root/.complete" ]; then
  echo "$root"
  exit 0
fi
if $offline; then
  echo "debian_root: no $name root ($suite with $packages) yet: run tools/install_dependencies.sh" >&2
  exit 1
fi
mkdir -p "$cache"
scratch=$(mktemp -d "$cache/.making-$suite-XXXXXX")
trap 'rm -rf "$scratch" "$scratch.log"' EXIT
echo "debian_root: making $name ($suite with $packages) in $root" >&2
debootstrap --variant=minbase --include="$packages" "$suite" "$scratch" >"$scratch.log" 2>&1 || {
  tail -20 "$scratch.log" >&2
  exit 1
}
rm -rf "$scratch"/var/cache/apt/archives/*.deb
touch "$scratch/.complete"
mv "$scratch" "$root"
echo "$root"
