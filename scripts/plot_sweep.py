#!/usr/bin/env python3
"""Draws one PNG per swept parameter from lm_experiment's sweep.csv.

usage: plot_sweep.py SWEEP_CSV OUT_DIR

For each key: success (with its 95 % interval) and step change against the value, one line per
follower, over all kinds of world. Writes OUT_DIR/sweep_<key>.png. Exits 2 on a bad file.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    return float(text) if text != "" else float("nan")


def load(path):
    sweeps = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        need = {"key", "value", "follower", "kind", "success_pct", "success_ci95", "step_change_pct"}
        if not need.issubset(reader.fieldnames or []):
            raise ValueError(f"{path}: expected the columns {', '.join(sorted(need))}")
        for row in reader:
            if row["kind"] != "all":
                continue
            key = sweeps.setdefault(row["key"], {"values": [], "lines": {}})
            if row["value"] not in key["values"]:
                key["values"].append(row["value"])
            key["lines"].setdefault(row["follower"], []).append(
                (row["value"], number(row["success_pct"]), number(row["success_ci95"]),
                 number(row["step_change_pct"])))
    return sweeps


def plot(key, sweep, out_dir):
    values = sweep["values"]
    x_of = {v: i for i, v in enumerate(values)}
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for follower, points in sweep["lines"].items():
        xs = [x_of[p[0]] for p in points]
        top.errorbar(xs, [p[1] for p in points], yerr=[p[2] for p in points], marker="o", capsize=3,
                     label=follower)
        bottom.plot(xs, [p[3] for p in points], marker="o", label=follower)
    top.set_ylabel("success % (95 % interval)")
    top.set_ylim(0, 105)
    top.grid(True, alpha=0.3)
    top.legend(title="follower")
    top.set_title(f"lm_nav: success and step change against {key}")
    bottom.set_ylabel("step change % (follower / scout)")
    bottom.set_xlabel(key)
    bottom.grid(True, alpha=0.3)
    bottom.set_xticks(range(len(values)))
    bottom.set_xticklabels(values)
    fig.tight_layout()
    path = os.path.join(out_dir, f"sweep_{key}.png")
    tmp = path + ".part.png"
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        sweeps = load(argv[1])
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_sweep: {e}", file=sys.stderr)
        return 2
    for key, sweep in sweeps.items():
        print(plot(key, sweep, argv[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
