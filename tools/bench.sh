#!/usr/bin/env bash
# The README's performance table: runs every Google Benchmark binary of a
# build (trike_bench_* under the build directory) with interleaved
# repetitions, the 90 s run to MP4, a slice of the 10 000-run sweep and the
# batch scaling of the thesis scenes, then writes the table between the
# README's performance markers (tools/bench_table.py, tools/readme_block.py):
# the machine, the commit and, for every aim, trike's number beside its
# baseline measured in the same run, and their ratio.
#
#   tools/bench.sh [--build DIR] [--readme FILE | --print] [--repetitions N] [--min-time SECONDS]
#                  [--no-video] [--no-sweep]
#
# Aims and their baselines:
#   thesis loop period  BM_ThesisLoopStep against BM_ThesisLoopC (the printed loop in C, float, -O2)
#   Bullet step         BM_BulletBareStep against BM_MujocoStep (the exported MJCF in MuJoCo)
#   90 s run to MP4     BM_Mp4Of90sRun, top and chase views, against 8 s and 25 s (--no-video: ~1.5 min less)
#   10 000-run sweep    --shard 0/20 of tools/sweep_bench.sh's sweep at --jobs 2, times 20, against 240 s
# DIR defaults to $TRIKE_BUILD_DIR or build/; it must hold a built trike
# (src/cli/trike) and the benchmark binaries. Builds nothing. FILE defaults
# to README.md; --print writes the table to standard output only. 5-7
# minutes on 2 shared cores. Not part of CI: the numbers are times of this machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; }

build="${TRIKE_BUILD_DIR:-$root/build}"
readme="$root/README.md"
min_time="0.3"
repetitions=5
video=1
sweep=1
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --build) build="$2"; shift ;;
    --readme) readme="$2"; shift ;;
    --print) readme="" ;;
    --repetitions) repetitions="$2"; shift ;;
    --min-time) min_time="$2"; shift ;;
    --no-video) video=0 ;;
    --no-sweep) sweep=0 ;;
    *) echo "bench.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
[[ "$repetitions" =~ ^[1-9][0-9]*$ ]] || { echo "bench.sh: --repetitions: expected a positive integer, got '$repetitions'" >&2; exit 2; }
[[ "$min_time" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "bench.sh: --min-time: expected seconds, got '$min_time'" >&2; exit 2; }
[ -z "$readme" ] || [ -f "$readme" ] || { echo "bench.sh: --readme: no file $readme" >&2; exit 2; }
build="$(cd "$build" && pwd)"
trike="$build/src/cli/trike"
[ -x "$trike" ] || { echo "bench.sh: no trike in $build/src/cli (build it first)" >&2; exit 2; }
[ "$sweep" = 0 ] || [ -x /usr/bin/time ] || { echo "bench.sh: the sweep slice needs /usr/bin/time (GNU time; or --no-sweep)" >&2; exit 2; }
work="$(mktemp -d "${TMPDIR:-/tmp}/trike-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
cd "$root"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
# Uncommitted changes to what is measured (the README, which receives the
# table, aside), as they stand when the run starts.
dirty=false
[ -z "$(git status --porcelain --untracked-files=no -- . ':!README.md' 2>/dev/null)" ] || dirty=true

# --- Google Benchmarks -------------------------------------------------------
# Repetitions interleaved at random, so that a baseline and its aim share the
# machine's moments of load; medians of the repetitions in the table.
bench_args=(--benchmark_format=json --benchmark_min_time="$min_time" --benchmark_repetitions="$repetitions"
            --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true)
mapfile -t benches < <(find -L "$build" -type f -name 'trike_bench_*' -perm -u+x | LC_ALL=C sort)
[ "${#benches[@]}" -gt 0 ] || { echo "bench.sh: no benchmark binaries (trike_bench_*) in $build" >&2; exit 2; }
for b in "${benches[@]}"; do
  name="$(basename "$b")"
  filter=()
  [ "$name" = trike_bench_render ] && filter=(--benchmark_filter=-BM_Mp4)  # the videos run once, below
  echo "== $name" >&2
  "$b" "${bench_args[@]}" "${filter[@]}" > "$work/$name.json" 2> "$work/$name.err" ||
    { echo "bench.sh: $name failed:" >&2; tail -5 "$work/$name.err" >&2; exit 1; }
  if [ "$name" = trike_bench_render ] && [ "$video" = 1 ]; then
    echo "== $name: BM_Mp4Of90sRun" >&2
    "$b" --benchmark_format=json --benchmark_filter=BM_Mp4 > "$work/$name.mp4.json" 2> "$work/$name.mp4.err" ||
      { echo "bench.sh: $name (MP4) failed:" >&2; tail -5 "$work/$name.mp4.err" >&2; exit 1; }
  fi
done

# --- Sweep slice ----------------------------------------------------------------
if [ "$sweep" = 1 ]; then
  slices=20
  echo "== sweep, --shard 0/$slices --jobs 2" >&2
  start="$(date +%s.%N)"
  /usr/bin/time -f '%U %S' -o "$work/sweep.time" "$trike" batch --sweep tests/bench/fig5_4b_sweep.toml \
    --plants thesis,exact --outputs summary --jobs 2 --shard "0/$slices" --quiet --out "$work/sweep" > /dev/null
  end="$(date +%s.%N)"
  pairs="$(($(wc -l < "$work/sweep/results.csv") - 1))"
  python3 - "$work/sweep.json" "$start" "$end" "$pairs" "$slices" "$(cat "$work/sweep.time")" <<'PY'
import json, sys
out, start, end, pairs, slices, user, sys_s = sys.argv[1], *map(float, sys.argv[2:4]), int(sys.argv[4]), int(sys.argv[5]), *map(float, sys.argv[6].split())
json.dump({"wall_s": end - start, "pairs": pairs, "fraction_inverse": slices, "jobs": 2, "cpu_s": user + sys_s}, open(out, "w"))
PY
fi

# --- Batch scaling -------------------------------------------------------------
mapfile -t scenes < <(LC_ALL=C ls scenes/fig5_*.toml)
plants="$("$trike" batch --help | sed -n 's/.*comma-separated plants (\([^)]*\)).*/\1/p' | head -1)"
declare -A wall
for jobs in 1 2; do
  echo "== batch, --jobs $jobs" >&2
  start="$(date +%s.%N)"
  "$trike" batch "${scenes[@]}" --plants all --jobs "$jobs" --quiet --out "$work/batch-j$jobs" > /dev/null
  end="$(date +%s.%N)"
  wall[$jobs]="$(awk -v a="$start" -v b="$end" 'BEGIN { printf("%.3f", b - a) }')"
done
if ! diff <(rev "$work/batch-j1/results.csv" | cut -d, -f2- | rev) <(rev "$work/batch-j2/results.csv" | cut -d, -f2- | rev) > /dev/null; then
  echo "bench.sh: --jobs 1 and --jobs 2 results differ (wall time aside): a determinism bug" >&2
  exit 1
fi
rows="$(($(wc -l < "$work/batch-j1/results.csv") - 1))"
own_sum="$(awk -F, 'NR > 1 { s += $NF } END { printf("%.3f", s) }' "$work/batch-j1/results.csv")"
cat > "$work/batch.json" <<EOF
{"scenes": ${#scenes[@]}, "plants": "${plants:-all}", "rows": $rows, "own_sum_s": $own_sum,
 "wall_s": {"1": ${wall[1]}, "2": ${wall[2]}}}
EOF

# --- The table ---------------------------------------------------------------------
python3 - "$work/machine.json" <<PY
import json, sys
json.dump({"date": "$(date -u '+%Y-%m-%d')", "commit": "$(git rev-parse --short HEAD 2>/dev/null || echo unknown)",
           "dirty": $( [ "$dirty" = true ] && echo True || echo False ),
           "cpu": "$(lscpu | sed -n 's/^Model name: *//p' | head -1)", "cores": $(nproc),
           "system": "$(uname -sr)", "compiler": "$(c++ --version 2>/dev/null | head -1 || echo 'compiler unknown')",
           "load_before": "$load_before", "load_after": "$(cut -d' ' -f1-3 /proc/loadavg)",
           "repetitions": $repetitions}, open(sys.argv[1], "w"))
PY
if [ -n "$readme" ]; then
  python3 "$root/tools/bench_table.py" "$work" --readme "$readme"
  echo "== wrote the performance table into $readme" >&2
else
  python3 "$root/tools/bench_table.py" "$work"
fi
