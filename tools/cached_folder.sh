# Sourced by the tools/ scripts that keep a folder in ~/.cache/spheremesh (venvs, Debian roots,
# sources). `cached_folder FOLDER WHAT MAKE [ARG...]` prints FOLDER if it is complete; else, unless
# the caller was given --offline (the build asks that way, so it never fetches), runs
# `MAKE SCRATCH ARG...` in a scratch folder beside it and renames that into place only once MAKE
# succeeded, so a cut-short run leaves nothing half made.
offline=false
if [ "${1:-}" = --offline ]; then
  offline=true
  shift
fi

cached_folder() {
  local folder=$1 what=$2 make=$3
  shift 3
  if [ -f "$folder/.complete" ]; then
    echo "$folder"
    return 0
  fi
  if $offline; then
    echo "$(basename "$0"): no $what yet: run tools/install_dependencies.sh" >&2
    return 1
  fi
  mkdir -p "$(dirname "$folder")"
  scratch=$(mktemp -d "$(dirname "$folder")/.making-XXXXXX")
  trap 'rm -rf "$scratch"' EXIT
  echo "$(basename "$0"): making $what in $folder" >&2
  "$make" "$scratch" "$@"
  touch "$scratch/.complete"
  mv "$scratch" "$folder"
  trap - EXIT
  echo "$folder"
}
