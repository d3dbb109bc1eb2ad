#!/usr/bin/env bash
# Installs what is missing, builds, and runs trike's whole test suite.
#   tools/test.sh             unit and integration tests (ctest), then the regression sets
#   tools/test.sh --sanitize  the same under AddressSanitizer + UndefinedBehaviorSanitizer
#   Without --sanitize it also runs the model, geometry, controller and scene tests under the
#   sanitizers (TRIKE_CORE_SANITIZE=0 skips) and each libFuzzer harness for TRIKE_FUZZ_SECONDS
#   (default 20; 0 skips), and builds without Bullet and rendering, installs that build and
#   builds the tests/downstream consumer against it (TRIKE_MINIMAL_BUILD=0 skips).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

tools/install-deps.sh

if [ "$sanitize" = 1 ]; then
  export TRIKE_BUILD_DIR="$root/build-sanitize"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  tools/build.sh -DTRIKE_SANITIZE=ON -DTRIKE_BUILD_BENCHMARKS=OFF
else
  export TRIKE_BUILD_DIR="$root/build"
  tools/build.sh
fi

echo "== unit and integration tests"
ctest --test-dir "$TRIKE_BUILD_DIR" --output-on-failure -j "$(nproc)"

echo "== bad-input table (tests/README.md) matches the binary's messages"
python3 tools/bad_inputs.py --trike "$TRIKE_BUILD_DIR/src/cli/trike" --check

echo "== regression sets (tests/regression/*.set)"
tools/regression.sh "$TRIKE_BUILD_DIR/src/cli/trike"

# The lowest layers' tests under ASan + UBSan on every CI run (about 2 min
# on 2 cores, build included); --sanitize runs the whole suite so.
# TRIKE_CORE_SANITIZE=0 skips it.
core_tests=(model_test reference_dynamics_test geometry_test controller_test force_rescaling_test
            thesis_loop_test exact_plant_test scene_test)
if [ "$sanitize" = 0 ] && [ "${TRIKE_CORE_SANITIZE:-1}" != 0 ]; then
  echo "== model, geometry, controller and scene tests under AddressSanitizer + UndefinedBehaviorSanitizer"
  san_build="$root/build-sanitize-core"
  cmake -S "$root" -B "$san_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRIKE_SANITIZE=ON \
        -DTRIKE_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$san_build" -j "${TRIKE_JOBS:-$(nproc)}" --target "${core_tests[@]}"
  for t in "${core_tests[@]}"; do
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$san_build/tests/$t" --gtest_brief=1
  done
fi

# The package as a user who wants only the model and the controller builds
# it: TRIKE_WITH_BULLET=OFF, TRIKE_WITH_RENDER=OFF, Eigen the consumer's only
# dependency. Its tests, then the installed package's consumer checked
# against the full build's `trike run` (the full build's own consumer test
# ran in ctest above). Its build shares ccache with the full one: under half
# a minute when warm, a few minutes on 2 cores when cold.
if [ "$sanitize" = 0 ] && [ "${TRIKE_MINIMAL_BUILD:-1}" != 0 ]; then
  echo "== without Bullet and rendering: build, tests, and the installed package's downstream consumer"
  min_build="$root/build-minimal"
  cmake -S "$root" -B "$min_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRIKE_WITH_BULLET=OFF \
        -DTRIKE_WITH_RENDER=OFF >/dev/null
  cmake --build "$min_build" -j "${TRIKE_JOBS:-$(nproc)}"
  ctest --test-dir "$min_build" --output-on-failure -j "$(nproc)"
  bash tests/downstream/check.sh "$min_build" "$TRIKE_BUILD_DIR/src/cli/trike"
fi

if [ "$sanitize" = 0 ] && [ "${TRIKE_FUZZ_SECONDS:-20}" != 0 ]; then
  echo "== fuzzers (${TRIKE_FUZZ_SECONDS:-20} s each)"
  tools/fuzz.sh "${TRIKE_FUZZ_SECONDS:-20}"
fi
