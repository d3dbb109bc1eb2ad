#!/usr/bin/env bash
# The performance table: runs every Google Benchmark binary of a build
# (trike_bench_* under the build directory), the batch scaling of the
# thesis set (scenes/fig5_*.toml on every plant, --jobs 1 and --jobs 2) and
# the 10 000-run sweep of tools/sweep_bench.sh, and writes a Markdown table,
# with the machine it ran on, to OUTPUT.
#
#   tools/bench.sh OUTPUT.md [--build DIR] [--min-time SECONDS] [--no-sweep]
#
# DIR defaults to $TRIKE_BUILD_DIR or build/; it must hold a built trike
# (src/cli/trike) and the benchmark binaries. Builds nothing. Run it on an
# otherwise idle machine: the numbers are wall and CPU times.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; }

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then usage; [ $# -ge 1 ] && exit 0 || exit 2; fi
output="$1"; shift
build="${TRIKE_BUILD_DIR:-$root/build}"
min_time="0.5"
sweep=1
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift ;;
    --min-time) min_time="$2"; shift ;;
    --no-sweep) sweep=0 ;;
    *) echo "bench.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
build="$(cd "$build" && pwd)"
trike="$build/src/cli/trike"
[ -x "$trike" ] || { echo "bench.sh: no trike in $build/src/cli (build it first)" >&2; exit 2; }
work="$(mktemp -d "${TMPDIR:-/tmp}/trike-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT

cpu="$(lscpu | sed -n 's/^Model name: *//p' | head -1)"
cores="$(nproc)"
commit="$(cd "$root" && git rev-parse --short HEAD 2>/dev/null || echo unknown)"

{
  echo "Measured by \`tools/bench.sh\` on $(date -u '+%Y-%m-%d'), commit $commit: $cpu, $cores cores"
  echo "($(uname -sr), $(c++ --version 2>/dev/null | head -1 || echo 'compiler unknown'))."
  echo
} > "$work/table.md"

# --- Google Benchmarks -------------------------------------------------------
mapfile -t benches < <(find -L "$build" -type f -name 'trike_bench_*' -perm -u+x | LC_ALL=C sort)
if [ "${#benches[@]}" -gt 0 ]; then
  {
    echo "| benchmark | time per iteration | CPU per iteration | iterations | counters |"
    echo "|---|---:|---:|---:|---|"
  } >> "$work/table.md"
  for b in "${benches[@]}"; do
    name="$(basename "$b")"
    echo "== $name" >&2
    if ! "$b" --benchmark_format=json --benchmark_min_time="$min_time" > "$work/$name.json" 2> "$work/$name.err"; then
      echo "| $name | failed: $(tail -1 "$work/$name.err" | tr '|' '/') | | | |" >> "$work/table.md"
      continue
    fi
    # One row per benchmark (aggregates too, when a benchmark repeats);
    # user counters, and items per second, go into the last column.
    jq -r --arg bin "$name" '
      def num: if . >= 100 then (. | round | tostring) elif . >= 10 then ((. * 10 | round) / 10 | tostring)
               else ((. * 1000 | round) / 1000 | tostring) end;
      def standard: ["name","family_index","per_family_instance_index","run_name","run_type","repetitions",
                     "repetition_index","threads","iterations","real_time","cpu_time","time_unit",
                     "aggregate_name","aggregate_unit","error_occurred","error_message","label"];
      .benchmarks[]
      | . as $b
      | ([to_entries[] | select(.key as $k | standard | any(. == $k) | not) | select(.value | type == "number")
          | "\(.key) = \(.value | num)"] | join(", ")) as $counters
      | "| \($bin): \(.name) | \(.real_time | num) \(.time_unit) | \(.cpu_time | num) \(.time_unit) | \(.iterations) | "
        + (if $b.error_occurred then "error: \($b.error_message)" else $counters end) + " |"
    ' "$work/$name.json" >> "$work/table.md"
  done
  echo >> "$work/table.md"
else
  echo "No benchmark binaries (trike_bench_*) in $build." >> "$work/table.md"
  echo >> "$work/table.md"
fi

# --- Batch scaling -------------------------------------------------------------
cd "$root"
mapfile -t scenes < <(LC_ALL=C ls scenes/fig5_*.toml)
plants="$("$trike" batch --help | sed -n 's/.*comma-separated plants (\([^)]*\)).*/\1/p' | head -1)"
declare -A wall
for jobs in 1 2; do
  echo "== batch, --jobs $jobs" >&2
  start="$(date +%s.%N)"
  "$trike" batch "${scenes[@]}" --plants all --jobs "$jobs" --quiet --out "$work/batch-j$jobs" > /dev/null
  end="$(date +%s.%N)"
  wall[$jobs]="$(awk -v a="$start" -v b="$end" 'BEGIN { printf("%.2f", b - a) }')"
done
if ! diff <(rev "$work/batch-j1/results.csv" | cut -d, -f2- | rev) <(rev "$work/batch-j2/results.csv" | cut -d, -f2- | rev) > /dev/null; then
  echo "bench.sh: --jobs 1 and --jobs 2 results differ (wall time aside): a determinism bug" >&2
  exit 1
fi
rows="$(($(wc -l < "$work/batch-j1/results.csv") - 1))"
run_sum="$(awk -F, 'NR > 1 { s += $NF } END { printf("%.2f", s) }' "$work/batch-j1/results.csv")"
{
  echo "Batch scaling: the ${#scenes[@]} thesis scenes on every plant (${plants:-all}), $rows runs of up to 200 s simulated;"
  echo "results identical for both (wall-time column aside). Sum of the runs' own wall times at --jobs 1: $run_sum s."
  echo
  echo "| trike batch | wall time | speed-up |"
  echo "|---|---:|---:|"
  echo "| --jobs 1 | ${wall[1]} s | 1.00 |"
  echo "| --jobs 2 | ${wall[2]} s | $(awk -v a="${wall[1]}" -v b="${wall[2]}" 'BEGIN { printf("%.2f", a / b) }') |"
} >> "$work/table.md"

# --- Large sweep ----------------------------------------------------------------
if [ "$sweep" = 1 ]; then
  echo >> "$work/table.md"
  "$root/tools/sweep_bench.sh" "$work/sweep.md" --trike "$trike" --jobs 2
  cat "$work/sweep.md" >> "$work/table.md"
fi

cp "$work/table.md" "$output"
echo "== wrote $output" >&2
