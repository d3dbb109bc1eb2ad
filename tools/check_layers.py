#!/usr/bin/env python3
"""Fails on an include that runs against trike's layering (ARCHITECTURE.md).

Every source directory has a rank; a file may include headers of its own
directory and of directories of lower rank only. Directories of equal rank
are peers and do not include each other. A source directory missing from the
table is an error too, so that a new directory is placed on purpose.

Usage: tools/check_layers.py [--root DIR]   (exit 0: clean, 1: violations)
"""

import argparse
import pathlib
import re
import sys

# Lowest first: a directory may include only those above it in this list.
LAYERS = [
    ["model"],                            # tricycle model, plant and sensor interfaces, the analytic plants
    ["geometry"],                         # planar obstacle shapes
    ["controller"],                       # the thesis controller and its laws
    ["bullet_world"],                     # the Bullet plant and raycast sensor
    ["scene"],                            # the scene description and its loader
    ["runner"],                           # closed/open-loop runs, outcomes, the plant registry
    ["recording"],                        # trajectory.csv, summary.json, scene.toml, run directories
    ["render", "batch", "export"],        # videos and plots, sweeps, URDF/MJCF export
    ["cli", "python"],                    # the trike command and, beside it, the Python module
]

# Where each directory lives: src/<dir> unless listed here.
OUTSIDE_SRC = {"controller": "controller", "bullet_world": "bullet_world", "python": "python"}

INCLUDE = re.compile(r'^\s*#\s*include\s*"([A-Za-z0-9_]+)/[^"]+"', re.MULTILINE)


def rank_table():
    return {d: rank for rank, layer in enumerate(LAYERS) for d in layer}


def source_files(root, directory):
    base = root / OUTSIDE_SRC.get(directory, "src/" + directory)
    return sorted(p for p in base.rglob("*") if p.suffix in {".hpp", ".cpp", ".h", ".cc"})


def violations(root):
    ranks = rank_table()
    found = []
    for existing in sorted((root / "src").iterdir()):
        if existing.is_dir() and existing.name not in ranks:
            found.append(f"src/{existing.name}: a source directory without a layer (add it to LAYERS in "
                         "tools/check_layers.py and to ARCHITECTURE.md)")
    for directory, rank in ranks.items():
        for path in source_files(root, directory):
            text = path.read_text(encoding="utf-8", errors="replace")
            for match in INCLUDE.finditer(text):
                target = match.group(1)
                if target == directory or target not in ranks:
                    continue  # own directory, or not a trike directory (e.g. nlohmann/, Eigen/)
                if ranks[target] >= rank:
                    line = text.count("\n", 0, match.start()) + 1
                    kind = "a peer" if ranks[target] == rank else "a higher layer"
                    found.append(f"{path.relative_to(root)}:{line}: includes {target}/, {kind} "
                                 f"({directory} is layer {rank}, {target} layer {ranks[target]})")
    return found


def self_test():
    """The check on planted trees: a clean one passes, each kind of violation is caught."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        for d in ("model", "runner", "render", "batch"):
            (root / "src" / d).mkdir(parents=True)
        (root / "src/model/plant.hpp").write_text('#include <vector>\n#include "model/state.hpp"\n')
        (root / "src/runner/runner.hpp").write_text('#include "model/plant.hpp"\n#include "nlohmann/json.hpp"\n')
        assert violations(root) == [], violations(root)
        (root / "src/model/plant.cpp").write_text('// x\n#include "runner/runner.hpp"\n')
        (root / "src/render/style.hpp").write_text('#include "batch/plan.hpp"\n')
        (root / "src/extra").mkdir()
        found = violations(root)
        assert len(found) == 3, found
        assert any(f.startswith("src/extra:") for f in found), found
        assert any(f.startswith("src/model/plant.cpp:2: includes runner/, a higher layer") for f in found), found
        assert any(f.startswith("src/render/style.hpp:1: includes batch/, a peer") for f in found), found
    print("self-test: clean tree passes; upward, peer and unplaced directories are caught")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=pathlib.Path(__file__).resolve().parent.parent, type=pathlib.Path)
    parser.add_argument("--self-test", action="store_true", help="check the checker on planted trees first")
    args = parser.parse_args()
    if args.self_test:
        self_test()
    found = violations(args.root)
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} include(s) against the layering (ARCHITECTURE.md)", file=sys.stderr)
        return 1
    print("layering: every include runs downward")
    return 0


if __name__ == "__main__":
    sys.exit(main())
