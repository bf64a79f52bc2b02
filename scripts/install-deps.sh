#!/usr/bin/env bash
# Installs what rotkey needs on Debian 12, only what is missing; quiet when nothing is.
#   scripts/install-deps.sh          build dependencies
#   scripts/install-deps.sh --test   also the test tools: pytest, scipy, jsonschema, pillow (PyPI),
#                                    Chromium (for the plot screenshot) and the Khronos
#                                    glTF-Validator, meshoptimizer's decoder, gltfpack 1.3, three.js and
#                                    glTF-Transform's CLI (npm), into
#                                    tests/validator/, and gltfpack, dpkg-dev, lintian, man-db
#                                    and zsh, assimp-utils and assimp-testmodels (Debian)
set -euo pipefail
cd "$(dirname "$0")/.."

want_tests=false
[[ "${1:-}" == "--test" ]] && want_tests=true

packages=(cmake ninja-build gcc g++ pkg-config libtinygltf-dev libglm-dev libcli11-dev
          nlohmann-json3-dev libstb-dev libgtest-dev libmeshoptimizer-dev python3 curl ca-certificates)
if $want_tests; then
  # gltfpack: the referee of the benchmark (bench/run.py) and of compact output.
  packages+=(python3-pip nodejs npm chromium time clang-14 libclang-rt-14-dev gltfpack)
  # FBX: the two animated Blender exports of assimp's test models, and assimp as their referee.
  packages+=(assimp-testmodels assimp-utils)
  # The installation and the Debian package (tests/install): cpack's Depends (dpkg-shlibdeps,
  # file), lintian, man and zsh.
  packages+=(dpkg-dev file lintian man-db zsh)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    # A tool may be present without its Debian package (python3 from pyenv, node from nodesource).
    case "$package" in
      python3) command -v python3 >/dev/null && continue ;;
      python3-pip) python3 -m pip --version >/dev/null 2>&1 && continue ;;
      nodejs) command -v node >/dev/null && continue ;;
      npm) command -v npm >/dev/null && continue ;;
    esac
    missing+=("$package")
  fi
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ufbx, the FBX reader: Debian does not package it. The crates.io crate ufbx 0.11.5 carries the
# C library's two files (ufbx 0.23.1, MIT or Unlicense); one pinned version, its checksum the
# one crates.io's index publishes, unpacked beside the build (never into the repository).
ufbx_crate=ufbx-0.11.5
ufbx_sha256=260522f1eb74139f0e78b29dd82a58e5437d728c5498024a39e5af7282694240
if [[ ! -f .deps/$ufbx_crate/ufbx/ufbx.c || ! -f .deps/$ufbx_crate/ufbx/ufbx.h ]]; then
  echo "install-deps: fetching $ufbx_crate (ufbx, the FBX reader) from crates.io"
  mkdir -p .deps
  download=$(mktemp .deps/$ufbx_crate.XXXXXX)
  trap 'rm -f "$download"' EXIT
  curl -fsSL --retry 3 -o "$download" "https://static.crates.io/crates/ufbx/$ufbx_crate.crate"
  if ! echo "$ufbx_sha256  $download" | sha256sum --check --quiet --strict; then
    echo "install-deps: $ufbx_crate.crate does not have the pinned SHA-256 $ufbx_sha256" >&2
    exit 1
  fi
  rm -rf ".deps/$ufbx_crate"
  tar -xzf "$download" -C .deps "$ufbx_crate/ufbx/ufbx.c" "$ufbx_crate/ufbx/ufbx.h" "$ufbx_crate/Cargo.toml"
  rm -f "$download"
  trap - EXIT
fi

$want_tests || exit 0

python_packages=(pytest scipy numpy jsonschema pillow)
if ! python3 -c "import pytest, scipy, numpy, jsonschema, PIL" 2>/dev/null; then
  echo "install-deps: installing ${python_packages[*]} from PyPI"
  # Debian's own python3 refuses pip installs into the system (PEP 668) unless told.
  python3 -m pip install -q "${python_packages[@]}" 2>/dev/null ||
    python3 -m pip install -q --break-system-packages "${python_packages[@]}"
fi

if [[ ! -f tests/validator/node_modules/gltf-validator/package.json || ! -f tests/validator/node_modules/meshoptimizer/package.json ||
      ! -f tests/validator/node_modules/gltfpack/package.json || ! -f tests/validator/node_modules/three/package.json ||
      ! -f tests/validator/node_modules/@gltf-transform/cli/package.json ]]; then
  echo "install-deps: installing gltf-validator, meshoptimizer, gltfpack, three and @gltf-transform/cli from npm"
  npm install --prefix tests/validator --no-package-lock --no-audit --no-fund --loglevel=error >/dev/null
fi
