#!/usr/bin/env bash
# The regression set: the runs listed in tests/regression/*.set, each set a
# `trike batch` with its own bounds file tests/regression/SET.bounds.toml and
# its scenes' [expect] blocks. A set pins one area's behaviour; adding a set
# moves no row of another. Builds nothing.
#
#   tools/regression.sh TRIKE_BINARY [--jobs N] [--out DIR] [SET ...]
#   tools/regression.sh TRIKE_BINARY --measure [--jobs N] [--out DIR] [SET ...]
#
# SET names a tests/regression/SET.set file (default: every set). Exit 0
# when every run succeeded, every [expect] held and every bound held; 1
# otherwise; 2 on bad usage. --measure runs the named sets and rewrites
# their bounds from them (measured values and margins written beside the
# bounds); do that only after a deliberate change of the physics or of the
# scenes, and say why in the commit.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; }

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then usage; [ $# -ge 1 ] && exit 0 || exit 2; fi
trike="$1"; shift
measure=0
jobs="${TRIKE_JOBS:-$(nproc)}"
out=""
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --measure) measure=1 ;;
    --jobs) jobs="$2"; shift ;;
    --out) out="$2"; shift ;;
    -*) echo "regression.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
    *) sets+=("$1") ;;
  esac
  shift
done
if [ ! -x "$trike" ]; then echo "regression.sh: $trike is not an executable (build trike first)" >&2; exit 2; fi
trike="$(cd "$(dirname "$trike")" && pwd)/$(basename "$trike")"
if [ -z "$out" ]; then out="$(mktemp -d "${TMPDIR:-/tmp}/trike-regression.XXXXXX")"; fi

# Relative paths, sorted bytewise, so the run ids do not depend on where the
# repository lies or on the locale.
cd "$root"
export LC_ALL=C
if [ ${#sets[@]} -eq 0 ]; then
  for f in tests/regression/*.set; do sets+=("$(basename "$f" .set)"); done
fi
for set in "${sets[@]}"; do
  if [ ! -f "tests/regression/$set.set" ]; then
    echo "regression.sh: no set '$set' (tests/regression/$set.set does not exist)" >&2; exit 2
  fi
done

# The batch arguments of a set file: comments and blank lines dropped, globs expanded.
set_args() {
  local line word matches
  while IFS= read -r line; do
    line="${line%%#*}"
    for word in $line; do
      if [[ "$word" == *[*?[]* ]]; then
        matches=($word)
        if [ ! -e "${matches[0]}" ]; then echo "regression.sh: $1: '$word' matches nothing" >&2; exit 2; fi
        printf '%s\n' "${matches[@]}"
      else
        printf '%s\n' "$word"
      fi
    done
  done < "$1"
}

failed=()
for set in "${sets[@]}"; do
  mapfile -t args < <(set_args "tests/regression/$set.set")
  bounds="tests/regression/$set.bounds.toml"
  dir="$out/$set"
  echo "== regression set '$set' ($(grep -cv '^\s*\(#\|$\)' "tests/regression/$set.set") lines of tests/regression/$set.set), --jobs $jobs -> $dir"
  if [ "$measure" = 1 ]; then
    status=0
    "$trike" batch "${args[@]}" --jobs "$jobs" --out "$dir" --write-bounds "$dir/bounds.toml" || status=$?
    if [ "$status" != 0 ]; then
      echo "regression.sh: not measuring '$set': some runs failed or an [expect] did not hold (see above)" >&2
      exit 1
    fi
    {
      echo "# Regression bounds of the set tests/regression/$set.set, measured with"
      echo "#   trike batch $(printf '%s ' "${args[@]}")"
      echo "# on $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)."
      echo "# Regenerate with: tools/regression.sh BUILD/src/cli/trike --measure $set"
      cat "$dir/bounds.toml"
    } > "$bounds"
    echo "== wrote $bounds"
    continue
  fi
  if [ ! -f "$bounds" ]; then
    echo "regression.sh: $bounds does not exist: measure the set first (--measure $set)" >&2; exit 2
  fi
  status=0
  "$trike" batch "${args[@]}" --jobs "$jobs" --out "$dir" --bounds "$bounds" || status=$?
  if [ "$status" = 2 ]; then
    echo "== regression set '$set' not run: bad input (exit 2)" >&2
    exit 2
  elif [ "$status" != 0 ]; then
    echo "== regression set '$set' FAILED (exit $status); results in $dir/results.csv" >&2
    failed+=("$set")
  else
    echo "== regression set '$set' passed"
  fi
done
[ "$measure" = 1 ] && exit 0
if [ ${#failed[@]} -gt 0 ]; then echo "== regression sets FAILED: ${failed[*]}" >&2; exit 1; fi
echo "== every regression set passed (${sets[*]})"
