#!/usr/bin/env bash
# The regression set: every thesis scene (scenes/fig5_*.toml) on every plant
# the binary has, plus the sweeps of tests/regression/ (8 initial headings of
# Fig. 5.1b, 4 random obstacle fields around Fig. 5.4b), checked
# against tests/regression/bounds.toml and the scenes' [expect] blocks.
# Builds nothing.
#
#   tools/regression.sh TRIKE_BINARY [--jobs N] [--out DIR]
#   tools/regression.sh TRIKE_BINARY --measure [--jobs N] [--out DIR]
#
# Exit 0 when every run succeeded, every [expect] held and every bound held;
# 1 otherwise; 2 on bad usage. --measure runs the same set and rewrites
# bounds.toml from it (measured values and margins written beside the bounds);
# do that only after a deliberate change of the physics or of the scenes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; }

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then usage; [ $# -ge 1 ] && exit 0 || exit 2; fi
trike="$1"; shift
measure=0
jobs="${TRIKE_JOBS:-$(nproc)}"
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --measure) measure=1 ;;
    --jobs) jobs="$2"; shift ;;
    --out) out="$2"; shift ;;
    *) echo "regression.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ ! -x "$trike" ]; then echo "regression.sh: $trike is not an executable (build trike first)" >&2; exit 2; fi
trike="$(cd "$(dirname "$trike")" && pwd)/$(basename "$trike")"
if [ -z "$out" ]; then
  out="$(mktemp -d "${TMPDIR:-/tmp}/trike-regression.XXXXXX")"
  rmdir "$out"  # trike batch creates it
fi
bounds="tests/regression/bounds.toml"

# Relative paths, sorted bytewise, so the run ids do not depend on where the
# repository lies or on the locale.
cd "$root"
mapfile -t scenes < <(LC_ALL=C ls scenes/fig5_*.toml)
args=(batch "${scenes[@]}" --sweep tests/regression/headings_sweep.toml --sweep tests/regression/random_sweep.toml --plants all --jobs "$jobs" --out "$out")

echo "== regression set: ${#scenes[@]} thesis scenes + headings and random sweeps, every plant, --jobs $jobs -> $out"
if [ "$measure" = 1 ]; then
  status=0
  "$trike" "${args[@]}" --write-bounds "$out/bounds.toml" || status=$?
  if [ "$status" != 0 ]; then
    echo "regression.sh: not measuring: some runs failed or an [expect] did not hold (see above)" >&2
    exit 1
  fi
  {
    echo "# Regression bounds of tools/regression.sh, measured with:"
    echo "#   trike batch scenes/fig5_*.toml --sweep tests/regression/headings_sweep.toml \\"
    echo "#     --sweep tests/regression/random_sweep.toml --plants all"
    echo "# on $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)."
    echo "# Regenerate with: tools/regression.sh BUILD/src/cli/trike --measure"
    cat "$out/bounds.toml"
  } > "$bounds"
  echo "== wrote $bounds"
  exit 0
fi

status=0
"$trike" "${args[@]}" --bounds "$bounds" || status=$?
if [ "$status" = 0 ]; then
  echo "== regression set passed"
else
  if [ "$status" = 2 ]; then
    echo "== regression set not run: bad input (exit 2)" >&2
    exit 2
  fi
  echo "== regression set FAILED (exit $status); results in $out/results.csv" >&2
  exit 1
fi
