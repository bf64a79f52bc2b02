#!/usr/bin/env bash
# Installs what rotkey needs on Debian 12, only what is missing; quiet when nothing is.
#   scripts/install-deps.sh          build dependencies
#   scripts/install-deps.sh --test   also the test tools: pytest, scipy, jsonschema, pillow (PyPI),
#                                    Chromium (for the plot screenshot) and the Khronos
#                                    glTF-Validator, meshoptimizer's decoder, gltfpack 1.3, three.js and
#                                    glTF-Transform's CLI (npm), into
#                                    tests/validator/, and gltfpack, dpkg-dev, lintian, man-db
#                                    and zsh (Debian)
set -euo pipefail
cd "$(dirname "$0")/.."

want_tests=false
[[ "${1:-}" == "--test" ]] && want_tests=true

packages=(cmake ninja-build g++ pkg-config libtinygltf-dev libglm-dev libcli11-dev
          nlohmann-json3-dev libstb-dev libgtest-dev libmeshoptimizer-dev python3)
if $want_tests; then
  # gltfpack: the referee of the benchmark (bench/run.py) and of compact output.
  packages+=(python3-pip nodejs npm chromium time clang-14 libclang-rt-14-dev gltfpack)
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
