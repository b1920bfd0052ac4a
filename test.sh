#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build (Release) and run
# the whole test suite. `./test.sh --slow` also runs the long tests
# (test suites named Slow*); `./test.sh --sanitize` runs the fast ones in an
# AddressSanitizer + UndefinedBehaviorSanitizer build.
set -euo pipefail
cd "$(dirname "$0")"
bash cmake/install-deps.sh
build=build
configure=(-DCMAKE_BUILD_TYPE=Release)
exclude=(-E '\.Slow')
case "${1:-}" in
  "") ;;
  --slow) exclude=() ;;
  --sanitize)
    # The fast tests under ASan + UBSan (docs/testing.md), in build-sanitize/.
    # The one leak suppressed is libOSMesa's own (OSMesaMakeCurrent), by name.
    build=build-sanitize
    configure+=(-DGOLFDRIVE_SANITIZE=ON)
    export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
    export LSAN_OPTIONS="suppressions=$PWD/cmake/sanitizers/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    ;;
  *) echo "usage: ./test.sh [--slow | --sanitize]" >&2; exit 2 ;;
esac
mkdir -p "$build"
cmake -S . -B "$build" "${configure[@]}" > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "${exclude[@]}"
