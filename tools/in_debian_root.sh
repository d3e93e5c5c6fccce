#!/usr/bin/env bash
# Runs a command inside the Debian root NAME (tools/debian_root.sh), in a private mount and PID
# namespace: /proc, a fresh /tmp and /dev/shm mounted, and each HOST:INSIDE folder bound at
# INSIDE. Nothing stays mounted after the command, whose exit status this returns.
#   tools/in_debian_root.sh blender13 --bind "$PWD:/spheremesh" -- blender --version
set -euo pipefail
root=$("$(dirname "$0")/debian_root.sh" --offline "$1")
shift
binds=()
while [ "${1:-}" = --bind ]; do
  binds+=("$2")
  shift 2
done
[ "${1:-}" = -- ] && shift
# Private /tmp and /dev/shm as well: the root's own are shared by every run in it, and runs in
# PID namespaces of their own have the same PIDs, which collide in files named after the PID
# (LLVM's OpenMP runtime registers itself in /dev/shm that way).
mounts="mount -t proc proc '$root/proc' && mount -t tmpfs tmpfs '$root/tmp' && mount -t tmpfs tmpfs '$root/dev/shm'"
for bind in ${binds[@]+"${binds[@]}"}; do
  mkdir -p "$root/${bind#*:}"
  mounts+=" && mount --bind '${bind%%:*}' '$root/${bind#*:}'"
done
exec unshare --mount --pid --fork -- bash -c "$mounts && exec chroot '$root' env -i PATH=/usr/bin:/bin HOME=/root LANG=C.UTF-8 \"\$@\"" in_debian_root "$@"
