#!/usr/bin/env bash
# Prints the path of the Debian root NAME of tools/debian_roots.txt (debootstrap minbase with
# that line's packages), making it on first use. Roots are cached outside the clone
# (~/.cache/spheremesh/roots), keyed by suite and packages. With --offline it only looks.
#   tools/debian_root.sh blender13
# Needs root and debootstrap.
set -euo pipefail
source "$(dirname "$0")/cached_folder.sh"
name=$1
read -r _ suite packages < <(grep -E "^$name " "$(dirname "$0")/debian_roots.txt") || {
  echo "debian_root: no root '$name' in tools/debian_roots.txt" >&2
  exit 2
}
packages=$(printf '%s\n' $packages | sort -u | paste -sd, -)

make_root() {
  local root=$1
  debootstrap --variant=minbase --include="$packages" "$suite" "$root" >"$root.log" 2>&1 || {
    tail -20 "$root.log" >&2
    rm -f "$root.log"
    return 1
  }
  rm -f "$root.log" "$root"/var/cache/apt/archives/*.deb
}

key=$(printf '%s %s' "$suite" "$packages" | sha256sum | cut -c1-12)
cached_folder "${SPHEREMESH_ROOT_CACHE:-$HOME/.cache/spheremesh/roots}/$suite-$key" \
  "$name root ($suite with $packages)" make_root
