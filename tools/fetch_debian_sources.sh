#!/usr/bin/env bash
# Prints the folder holding the sources the portable wheel build compiles (bindings/portable/),
# fetching them on first use: the source packages of SuiteSparse (CHOLMOD, its orderings, METIS)
# and Eigen (its BLAS and LAPACK) from Debian 12, and of LLVM (the OpenMP runtime) from Debian 13,
# through apt-get source with a private source list (the system's apt set-up is left alone). Cached outside the clone
# (~/.cache/spheremesh/sources), keyed by the package versions. With --offline it only looks.
set -euo pipefail
source "$(dirname "$0")/cached_folder.sh"
# Each source package's upstream tarball, with its SHA-256. LLVM's runtime comes from Debian 13:
# the release of the clang that zig 0.14 is (build_requirements.txt).
PACKAGES=(suitesparse=1:5.12.0+dfsg-2 eigen3=3.4.0-4 llvm-toolchain-19=1:19.1.7-3)
TARBALLS=(
  "suitesparse_5.12.0+dfsg.orig.tar.xz bb106c43049138c19675cd70322e72ff8e4fd8bdcab3a096307fd78488913faf"
  "eigen3_3.4.0.orig.tar.bz2 b4c198460eba6f28d34894e3a5710998818515104d6e74e5cc331ce31e46e626"
  "llvm-toolchain-19_19.1.7.orig.tar.xz ae498f3bc58ae2d9f64ef5f0c035c4240152bf015a5b7738b15c22e93bdc97ce"
)

fetch_sources() {
  local sources=$1
  mkdir -p "$sources/apt/lists/partial" "$sources/apt/sources" "$sources/download"
  for list in /etc/apt/sources.list.d/*.sources; do
    sed 's/^Types: deb$/Types: deb-src/' "$list" >"$sources/apt/sources/$(basename "$list")"
    sed 's/^Types: deb$/Types: deb-src/; s/bookworm/trixie/g' "$list" >"$sources/apt/sources/trixie-$(basename "$list")"
  done
  apt_options=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$sources/apt/sources"
               -o "Dir::State::Lists=$sources/apt/lists" -o APT::Sandbox::User=root)
  echo "fetch_debian_sources: fetching ${PACKAGES[*]}" >&2
  apt-get "${apt_options[@]}" update -qq >&2
  # Only the upstream tarballs are used, checked below: a mirror that lacks a package's Debian
  # files (seen for Debian 13's) fails apt-get without costing anything needed.
  (cd "$sources/download" && apt-get "${apt_options[@]}" source --download-only -qq "${PACKAGES[@]}" >&2) || true
  for tarball in "${TARBALLS[@]}"; do
    read -r name digest <<<"$tarball"
    if ! echo "$digest  $sources/download/$name" | sha256sum --check --status 2>/dev/null; then
      echo "fetch_debian_sources: $name is missing or does not match its SHA-256" >&2
      exit 1
    fi
  done
  tar -xJf "$sources"/download/suitesparse_*.orig.tar.xz -C "$sources"
  mv "$sources"/SuiteSparse-* "$sources/SuiteSparse"
  tar -xjf "$sources"/download/eigen3_*.orig.tar.bz2 -C "$sources"
  mv "$sources"/eigen-* "$sources/eigen"
  tar -xJf "$sources"/download/llvm-toolchain-19_*.orig.tar.xz -C "$sources" --wildcards '*/openmp/*' '*/cmake/*'
  mv "$sources"/llvm-toolchain-19_*/openmp "$sources/openmp"
  mv "$sources"/llvm-toolchain-19_*/cmake "$sources/cmake"
  rm -rf "$sources"/download "$sources"/apt "$sources"/llvm-toolchain-19_*
}

cached_folder "${SPHEREMESH_SOURCE_CACHE:-$HOME/.cache/spheremesh/sources}/debian-$(printf '%s\n' "${PACKAGES[@]}" | sha256sum | cut -c1-12)" \
  "sources for the portable build" fetch_sources
