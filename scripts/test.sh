#!/usr/bin/env bash
# Installs what is missing (build and test tools), builds with warnings as errors, and runs
# every test through CTest; then the same suite again on a build with AddressSanitizer and
# UndefinedBehaviorSanitizer, where any memory error, leak or undefined behaviour fails it;
# then each libFuzzer target for 15 s (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --test
scripts/build.sh build -DROTKEY_WERROR=ON
(cd build && ctest --output-on-failure -j"$(nproc)")
# -O1: the sanitizers find the same faults, and the build takes 2.7 min instead of 6.6 here;
# without -DNDEBUG, so that the asserts of internal invariants are checked too.
scripts/build.sh build-sanitize -DROTKEY_WERROR=ON -DROTKEY_SANITIZE=ON -DCMAKE_CXX_FLAGS_RELEASE="-O1"
(cd build-sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure -j"$(nproc)")
scripts/fuzz.sh 15
