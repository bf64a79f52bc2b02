#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang into build-fuzz/ and runs each for SECONDS
# (default 15), starting from the files of tests/data (the hostile corpus and its valid twins,
# real assets and clips). Any crash, sanitizer report, leak, hang (10 s on one input) or
# allocation past 2 GiB fails, with the input saved in build-fuzz/crashes/. What the fuzzers
# learn stays in build-fuzz/corpus/ for the next run. Skipped when clang is not installed.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-15}
cxx=$(command -v clang++-14 || command -v clang++ || true)
cc=$(command -v clang-14 || command -v clang || true)  # ufbx is C
if [[ -z $cxx || -z $cc ]]; then
  echo "fuzz: clang++ is not installed; skipped"
  exit 0
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" -DROTKEY_FUZZ=ON \
  -DROTKEY_TESTS=OFF -DROTKEY_WERROR=ON -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g" >/dev/null
cmake --build build-fuzz --target fuzz_json_keyframes fuzz_resample fuzz_gltf fuzz_bvh fuzz_fbx -- -j"$(nproc)" | grep -v -e "^\[" -e "no work to do" || true

fuzz() {
  local target=$1
  shift
  mkdir -p "build-fuzz/corpus/$target" build-fuzz/crashes
  # Inputs up to 64 KiB: long enough for every case of the corpus but its deepest nesting.
  if ! "build-fuzz/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="build-fuzz/crashes/$target-" "build-fuzz/corpus/$target" "$@" \
      >"build-fuzz/$target.log" 2>&1; then
    tail -n 60 "build-fuzz/$target.log"
    echo "fuzz: $target failed; the input that did it is in build-fuzz/crashes/"
    return 1
  fi
  local runs peak
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "build-fuzz/$target.log")
  peak=$(sed -n 's/^stat::peak_rss_mb: *//p' "build-fuzz/$target.log")
  echo "fuzz: $target: $runs inputs in ${seconds}s, no failure (peak ${peak} MB)"
}

fuzz fuzz_json_keyframes tests/data/bad/json samples
fuzz fuzz_resample tests/data/bad/json samples
fuzz fuzz_gltf tests/data/bad/gltf tests/data/bad/glb tests/data/gltf
fuzz fuzz_bvh tests/data/bad/bvh tests/data/bvh
# FBX: the generated files of tests/data/fbx, and Debian's assimp test models where installed.
fuzz fuzz_fbx tests/data/fbx $( [[ -d /usr/share/assimp/models/FBX ]] && echo /usr/share/assimp/models/FBX )
