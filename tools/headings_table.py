#!/usr/bin/env python3
"""The README's initial-heading table from a batch's results.csv (the
regression set's, or `trike batch --sweep tests/regression/headings_sweep.toml
--plants all`): one row per start.heading_deg, one column per plant.

usage: tools/headings_table.py RESULTS_CSV [--readme README.md]
"""
import argparse
import csv


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("--readme")
    args = ap.parse_args()
    cells, plants = {}, []
    with open(args.results, newline="") as f:
        for row in csv.DictReader(f):
            if not row.get("start.heading_deg"):
                continue
            heading = float(row["start.heading_deg"])
            if row["plant"] not in plants:
                plants.append(row["plant"])
            text = "reached %.1f s" % float(row["reach_time_s"]) if row["outcome"] == "reached" else row["outcome"]
            cells.setdefault(heading, {})[row["plant"]] = text
    lines = ["| heading | " + " | ".join(plants) + " |", "|---:|" + "---|" * len(plants)]
    for heading in sorted(cells):
        lines.append("| %g° | " % heading + " | ".join(cells[heading].get(p, "-") for p in plants) + " |")
    table = "\n".join(lines) + "\n"
    print(table)
    if args.readme:
        text = open(args.readme).read()
        begin, end = "<!-- headings:begin -->", "<!-- headings:end -->"
        i, j = text.index(begin) + len(begin), text.index(end)
        open(args.readme, "w").write(text[:i] + "\n" + table + text[j:])


if __name__ == "__main__":
    main()
