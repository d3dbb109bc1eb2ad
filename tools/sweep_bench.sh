#!/usr/bin/env bash
# The large-sweep measurement of the performance table: the 10 000 runs of
# tests/bench/fig5_4b_sweep.toml on the thesis and exact plants with
# `trike batch --outputs summary --jobs JOBS`, under /usr/bin/time -v, and
# writes a Markdown paragraph and table to OUTPUT: wall time, runs and pairs
# per second per core, max RSS, the CPU time the batch got, and the batch
# efficiency (sum of the pairs' own wall times / (wall time x jobs)).
#
#   tools/sweep_bench.sh OUTPUT.md [--trike PATH] [--jobs N] [--shard I/N] [--note TEXT]
#
# --shard runs a slice only (for a quick look); --note is printed beside the
# numbers (say there, for instance, that the machine was loaded).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }
if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then usage; [ $# -ge 1 ] && exit 0 || exit 2; fi
output="$1"; shift
trike="${TRIKE_BUILD_DIR:-$root/build}/src/cli/trike"
jobs=2
shard=""
note=""
while [ $# -gt 0 ]; do
  case "$1" in
    --trike) trike="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --shard) shard="$2"; shift ;;
    --note) note="$2"; shift ;;
    *) echo "sweep_bench.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$trike" ] || { echo "sweep_bench.sh: no trike at $trike (build it first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "sweep_bench.sh: needs /usr/bin/time (GNU time)" >&2; exit 2; }
work="$(mktemp -d "${TMPDIR:-/tmp}/trike-sweep.XXXXXX")"
trap 'rm -rf "$work"' EXIT
sweep="$root/tests/bench/fig5_4b_sweep.toml"
args=(batch --sweep "$sweep" --plants thesis,exact --outputs summary --jobs "$jobs" --quiet --out "$work/out")
[ -n "$shard" ] && args+=(--shard "$shard")
echo "== trike ${args[*]}" >&2
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -v -o "$work/time.txt" "$trike" "${args[@]}" > "$work/stdout.txt" || true
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
results="$work/out/results.csv"
[ -f "$results" ] || { echo "sweep_bench.sh: the batch wrote no results" >&2; cat "$work/stdout.txt" >&2; exit 1; }
field() { sed -n "s/^[[:space:]]*$1: *//p" "$work/time.txt" | head -1; }
elapsed="$(field 'Elapsed (wall clock) time (h:mm:ss or m:ss)')"
wall="$(echo "$elapsed" | awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; printf("%.1f", s) }')"
user="$(field 'User time (seconds)')"
sys="$(field 'System time (seconds)')"
rss_kb="$(field 'Maximum resident set size (kbytes)')"
commit="$(cd "$root" && git rev-parse --short HEAD 2>/dev/null || echo unknown)"
# Columns by name: wall_time_s (last), outcome, plant, the run id.
read -r pairs runs ok own_sum < <(awk -F, '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  { ++pairs; ids[$col["id"]] = 1; own += $NF; if ($col["outcome"] == "reached") ++reached }
  END { n = 0; for (k in ids) ++n; printf("%d %d %d %.1f\n", pairs, n, reached, own) }' "$results")
awk -v wall="$wall" -v jobs="$jobs" -v user="$user" -v sys="$sys" -v rss="$rss_kb" -v pairs="$pairs" -v runs="$runs" \
    -v reached="$ok" -v own="$own_sum" -v commit="$commit" -v note="$note" -v shard="$shard" -v lb="$load_before" -v la="$load_after" \
    -v cpu="$(lscpu | sed -n 's/^Model name: *//p' | head -1)" -v cores="$(nproc)" -v date="$(date -u '+%Y-%m-%d')" 'BEGIN {
  printf("Large sweep, measured by `tools/sweep_bench.sh` on %s, commit %s (%s, %s cores): `trike batch --sweep ", date, commit, cpu, cores)
  printf("tests/bench/fig5_4b_sweep.toml --plants thesis,exact --outputs summary --jobs %d%s`, %d runs on 2 plants = %d pairs ", jobs, shard == "" ? "" : " --shard " shard, runs, pairs)
  printf("(%d reached). Load average before/after: %s / %s.", reached, lb, la)
  if (note != "") printf(" %s", note)
  printf("\n\n| wall time | runs/s per core | pairs/s per core | CPU time (user + sys) | CPU share got | batch efficiency | max RSS |\n")
  printf("|---:|---:|---:|---:|---:|---:|---:|\n")
  printf("| %.1f s | %.1f | %.1f | %.1f s | %.0f %% | %.2f | %.0f MB |\n", wall, runs / wall / jobs, pairs / wall / jobs,
         user + sys, 100 * (user + sys) / (wall * jobs), own / (wall * jobs), rss / 1024)
  printf("\nCPU share got = CPU time / (wall time x jobs); batch efficiency = sum of the pairs'"'"' own wall times (%.1f s) / (wall time x jobs).\n", own)
}' > "$output"
cat "$output" >&2
