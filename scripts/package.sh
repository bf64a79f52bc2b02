#!/usr/bin/env bash
# Makes the Debian package rotkey_<version>_amd64.deb from a build made by scripts/build.sh
# (default build/) into a folder (default the build's): the executable stripped, the manual page, the completions and
# the documentation under /usr, its Depends found by dpkg-shlibdeps (dpkg-dev).
#   scripts/package.sh [BUILD [OUT]]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=$(realpath "${1:-build}")
out_dir=$(realpath -m "${2:-$build_dir}")
mkdir -p "$out_dir"
(cd "$out_dir" && cpack -G DEB --config "$build_dir/CPackConfig.cmake" -B "$out_dir" >/dev/null)
rm -rf "$out_dir/_CPack_Packages"
ls "$out_dir"/rotkey_*_amd64.deb
