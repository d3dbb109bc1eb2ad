#!/usr/bin/env bash
# trike's main job: installs what is missing, builds, runs the thesis's
# Fig. 5.4b scene on the thesis loop, the exact plant and Bullet, compares
# them, renders the comparison figure, a video and the time-series figures;
# then runs Fig. 5.4b with both control laws on Bullet beside the thesis loop
# (`trike compare --laws thesis,curvature`), with its figure and video, and
# says where the outputs are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
tools/install-deps.sh
echo "demo: building (a few minutes the first time)" >&2
tools/build.sh >/dev/null
trike="$root/build/src/cli/trike"
out="$root/out/demo/fig5_4b"
laws="$root/out/demo/fig5_4b_laws"
rm -rf "$out" "$laws"
"$trike" compare scenes/fig5_4b.toml --out "$out" --video "$out/fig5_4b.mp4"
/usr/bin/python3 tools/plot.py "$out" --out "$out/figures"
"$trike" compare scenes/fig5_4b.toml --out "$laws" --plants thesis,bullet --laws thesis,curvature \
  --video "$laws/fig5_4b_laws.mp4"
/usr/bin/python3 tools/plot.py "$laws" --out "$laws/figures"
cat <<TXT

demo outputs in $out:
  compare.json, compare.png        the three plants side by side (top view)
  fig5_4b.mp4                      the runs as a video
  figures/*.png                    T(t), Q(t), tau_1(t), steering, clearance, plant differences
  thesis/ exact/ bullet/           each run's trajectory.csv, summary.json, scene.toml

and in $laws:
  compare.json, compare.png        the thesis loop, and Bullet under the thesis and the curvature law
  fig5_4b_laws.mp4                 the three runs as a video
  figures/*.png                    their time series
  thesis-thesis/ bullet-thesis/ bullet-curvature/   the runs
TXT
