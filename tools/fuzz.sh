#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang into build-fuzz and
# runs each for SECONDS (default 60) on a seed corpus made from scenes/,
# tests/regression/ sweeps, a few command files and the committed corpora of
# tests/fuzz/corpus/<harness>/ (seeds, and every crash input kept as a
# regression input, replayed on each run). Prints each harness's executions
# and exits non-zero on a crash, leak, timeout or sanitizer report (the
# reproducer is left as build-fuzz/crash-* or leak-*/timeout-*).
#   tools/fuzz.sh [SECONDS]
#   tools/fuzz.sh --long       # an hour per harness
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${1:-60}"
if [ "$seconds" = "--long" ]; then seconds=3600; fi
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
build="${TRIKE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${TRIKE_JOBS:-$(nproc)}"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRIKE_FUZZ=ON \
  -DTRIKE_BUILD_TESTS=OFF -DTRIKE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target scene_fuzzer sweep_fuzzer command_fuzzer render_fuzzer

# Seed corpora, rebuilt each time from the repository's own inputs; what the
# fuzzers add lives next to them in build-fuzz/corpus/ and carries over.
seed="$build/seed"
rm -rf "$seed"
mkdir -p "$seed/scene" "$seed/sweep" "$seed/command" "$seed/render" \
  "$build/corpus/scene" "$build/corpus/sweep" "$build/corpus/command" "$build/corpus/render"
for name in scene sweep command render; do
  if [ -d "tests/fuzz/corpus/$name" ]; then cp tests/fuzz/corpus/"$name"/* "$seed/$name/" 2>/dev/null || true; fi
done
cp scenes/*.toml "$seed/scene/"
cp tests/regression/*sweep*.toml "$seed/sweep/" 2>/dev/null || true
# Sweeps over the fuzzer's own base scene, so that mutations reach the axes.
printf 'base = "base.toml"\n[axes]\n"start.heading_deg" = [0.0, 45.0]\n"controller.stiffness_N_per_m" = { from = 0.5, to = 1.5, count = 3 }\n' >"$seed/sweep/axes.toml"
printf 'base = "base.toml"\n[axes]\n"obstacles[0].radius_m" = { from = 1.0, to = 2.0, step = 0.5 }\n[random_obstacles]\ncount = 3\nradius_m = [0.3, 0.8]\nseeds = [1, 2]\narea = { x = [2.0, 9.0], y = [2.0, 9.0] }\n' >"$seed/sweep/random.toml"
printf 't_s,drive_torque_Nm,steer_cmd_rad\n0,1.5,0\n0.5,1.0,0.1\n1.0,0,-0.2\n' >"$seed/command/basic.csv"
printf 'x_m,t_s,steer_cmd_rad,drive_torque_Nm,extra\n1,0.00,0,2,a\n\n2,0.01,+0.5,-1e-3,b\n' >"$seed/command/reordered.csv"
if [ -f tests/regression/commands.csv ]; then cp tests/regression/commands.csv "$seed/command/"; fi

status=0
for name in scene sweep command render; do
  log="$build/fuzz-$name.log"
  # -timeout: one input taking longer than 10 s counts as a hang; -rss_limit_mb: a leak or blow-up.
  if (cd "$build" && "./tests/fuzz/${name}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=8192 -print_final_stats=1 "corpus/$name" "seed/$name") >"$log" 2>&1; then
    result="ok"
  else
    result="FAILED (see $log)"
    status=1
  fi
  runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')"
  echo "fuzz ${name}_fuzzer: ${seconds} s, ${runs} executions, coverage ${cov} edges: ${result}"
done
exit "$status"
