#!/usr/bin/env bash
# trike's main job: installs what is missing, builds, runs the thesis's
# Fig. 5.4b scene and says where the outputs are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
tools/install-deps.sh
tools/build.sh >/dev/null
out="$root/out/demo"
rm -rf "$out/fig5_4b"
build/src/cli/trike run scenes/fig5_4b.toml --plant thesis --out "$out/fig5_4b"
echo "outputs: $out/fig5_4b/{trajectory.csv,summary.json,scene.toml}"
