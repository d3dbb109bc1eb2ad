#!/usr/bin/env bash
# Exports every scene of scenes/ with the trike binary, as a user would, and
# checks the files with an independent reader:
#   export_check.sh urdf TRIKE CHECK_URDF       check_urdf (liburdfdom-tools) on each URDF
#   export_check.sh mjcf TRIKE MUJOCO_CHECK     MuJoCo compiles each MJCF (trike_mujoco_check --load)
# Exits 77 ("skipped", ctest's SKIP_RETURN_CODE) when the checker was not
# found at configure time, saying so.
set -euo pipefail
mode="$1" trike="$2" checker="${3:-}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ -z "$checker" ] || [ ! -x "$checker" ]; then
  case "$mode" in
    urdf) echo "skipped: check_urdf (Debian's liburdfdom-tools) was not found at configure time; tools/install-deps.sh installs it" ;;
    mjcf) echo "skipped: MuJoCo (Debian's libmujoco-dev) was not found at configure time; tools/install-deps.sh installs it" ;;
  esac
  exit 77
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/trike-export-check.XXXXXX")"
trap 'rm -rf "$work"' EXIT
checked=0
for scene in "$root"/scenes/*.toml; do
  name="$(basename "$scene" .toml)"
  obstacles="$(grep -c '^\[\[obstacles\]\]' "$scene" || true)"
  if [ "$mode" = urdf ]; then
    "$trike" export "$scene" --format urdf --out "$work/$name.urdf" > /dev/null
    "$checker" "$work/$name.urdf" > "$work/$name.log" || { cat "$work/$name.log"; echo "FAIL: $name.urdf"; exit 1; }
    grep -q "root Link: frame has 3 child(ren)" "$work/$name.log" || { cat "$work/$name.log"; echo "FAIL: $name.urdf tree"; exit 1; }
    if [ "$obstacles" -gt 0 ]; then
      "$checker" "$work/${name}_obstacles.urdf" > "$work/$name.obstacles.log" || { cat "$work/$name.obstacles.log"; echo "FAIL: ${name}_obstacles.urdf"; exit 1; }
      grep -q "root Link: world has $obstacles child(ren)" "$work/$name.obstacles.log" || { cat "$work/$name.obstacles.log"; echo "FAIL: ${name}_obstacles.urdf: expected $obstacles obstacles"; exit 1; }
    elif [ -e "$work/${name}_obstacles.urdf" ]; then
      echo "FAIL: $name has no obstacles but an obstacle file was written"; exit 1
    fi
  else
    "$trike" export "$scene" --format mjcf --out "$work/$name.xml" > /dev/null
    "$checker" --load "$work/$name.xml" "$obstacles" || { echo "FAIL: $name.xml"; exit 1; }
  fi
  checked=$((checked + 1))
done
[ "$checked" -gt 0 ] || { echo "FAIL: no scenes in $root/scenes"; exit 1; }
echo "$mode: $checked scenes exported and checked"
