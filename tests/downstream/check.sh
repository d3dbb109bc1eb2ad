#!/usr/bin/env bash
# The installed package used by a project of its own (tests/downstream):
#   check.sh BUILD_DIR [TRIKE]
# installs BUILD_DIR into a temporary prefix, configures and builds this
# directory against it (find_package(trike COMPONENTS model controller)),
# runs the consumer's Fig. 5.1a loop on the exact plant, builds and runs a
# second program linking every installed component, and, given the trike
# executable TRIKE, compares its numbers with `trike run scenes/fig5_1a.toml
# --plant exact`. Without TRIKE (a build without rendering has none) the
# consumer's own check of its reach time against the regression window stands.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$1"
trike="${2:-}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
echo "installed: $(find "$tmp/prefix/include/trike" -name '*.hpp' | wc -l) headers," \
     "$(find "$tmp/prefix/lib" -maxdepth 1 -name 'libtrike_*' | wc -l) libraries," \
     "$(ls "$tmp/prefix/lib/cmake/trike" | tr '\n' ' ')"

# No package registry and no system prefix: the package must come from the
# temporary prefix alone.
cmake -S "$here" -B "$tmp/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
found="$(sed -n 's/^trike_DIR:PATH=//p' "$tmp/build/CMakeCache.txt")"
if [ "$found" != "$tmp/prefix/lib/cmake/trike" ]; then
  echo "find_package(trike) found '$found', not the temporary prefix"; exit 1
fi
# model and controller need Eigen alone: no pkg-config lookup (toml++,
# Bullet, OSMesa) may have happened for them.
if grep -q '^PKG_CONFIG_EXECUTABLE:' "$tmp/build/CMakeCache.txt" || ! grep -q '^Eigen3_DIR:' "$tmp/build/CMakeCache.txt"; then
  echo "find_package(trike COMPONENTS model controller) looked for more than Eigen:"
  grep -E '^(Eigen3_DIR|PKG_CONFIG_EXECUTABLE|[A-Z]+_FOUND|nlohmann_json_DIR):' "$tmp/build/CMakeCache.txt"; exit 1
fi
cmake --build "$tmp/build" -j "${TRIKE_JOBS:-2}" >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }

"$tmp/build/fig5_1a_exact_loop" >"$tmp/consumer.txt"
cat "$tmp/consumer.txt"

# Every installed component, linked into one program, which checks that the
# loop's hand-written setup is scenes/fig5_1a.toml.
cmake -S "$here" -B "$tmp/build-every" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DTRIKE_DOWNSTREAM_EVERY_COMPONENT=ON >"$tmp/configure-every.log" ||
  { cat "$tmp/configure-every.log"; exit 1; }
cmake --build "$tmp/build-every" -j "${TRIKE_JOBS:-2}" --target fig5_1a_scene_check >"$tmp/build-every.log" ||
  { cat "$tmp/build-every.log"; exit 1; }
"$tmp/build-every/fig5_1a_scene_check" "$root/scenes/fig5_1a.toml"
[ -n "$trike" ] || { echo "no trike executable given: the consumer's own window check only"; exit 0; }

"$trike" run "$root/scenes/fig5_1a.toml" --plant exact --out "$tmp/run" >/dev/null
python3 - "$tmp/consumer.txt" "$tmp/run/summary.json" <<'PY'
import json, math, sys
consumer = dict((k, float(v)) for k, v in (line.split() for line in open(sys.argv[1])))
summary = json.load(open(sys.argv[2]))
goal = (10.0, 10.0)  # scenes/fig5_1a.toml
error = math.hypot(consumer["final_x_m"] - goal[0], consumer["final_y_m"] - goal[1])
# The same library code on the same inputs in the same order: the reach time
# must be the same control period (half a period tells periods apart), and
# the path length, a sum of about 2600 steps of about 5 mm each, may differ only
# by round-off of the order of 1e-15 m per step (the consumer adds in its own
# compilation unit); 1e-9 m is far above that and far below any change of
# the loop, which moves it by millimetres.
checks = [
    ("reach_time_s", consumer["reach_time_s"], summary["reach_time_s"], 0.005),
    ("path_length_m", consumer["path_length_m"], summary["path_length_m"], 1e-9),
    ("final_position_error_m", error, summary["final_position_error_m"], 1e-9),
]
bad = False
for name, mine, theirs, tol in checks:
    ok = abs(mine - theirs) <= tol
    bad |= not ok
    print(f"{name}: consumer {mine!r}, trike run {theirs!r}, |diff| {abs(mine - theirs):.3g} <= {tol:g}: "
          + ("ok" if ok else "FAILED"))
sys.exit(1 if bad else 0)
PY
