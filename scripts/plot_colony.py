#!/usr/bin/env python3
"""Draws the colony's plots from lm_colony's summary.csv and food_over_time.csv.

usage: plot_colony.py STUDY_DIR [OUT_DIR]

Writes to OUT_DIR (default STUDY_DIR):
  colony_food.png   units delivered over time at the headline size, one line per arm (95 % band)
  colony_size.png   food per 1000 ticks against colony size, one line per arm (95 % intervals)
  colony_ratio.png  each arm's throughput over the oracle's and over search's, against colony size
  colony_loss.png   the shared colony's food per 1000 ticks against link loss (when the study had losses)
Exits 2 on a missing or bad file.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ARM_ORDER = ["shared", "paper", "private", "search", "oracle"]


def number(text):
    return float(text) if text != "" else float("nan")


def read(path, need):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if not set(need).issubset(reader.fieldnames or []):
            raise ValueError(f"{path}: expected the columns {', '.join(sorted(need))}")
        return list(reader)


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    tmp = path + ".part.png"
    fig.tight_layout()
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def arms_of(rows):
    present = {r["arm"] for r in rows}
    return [a for a in ARM_ORDER if a in present]


def plot_food(rows, out_dir):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for arm in arms_of(rows):
        points = [r for r in rows if r["arm"] == arm]
        t = [int(r["tick"]) for r in points]
        m = [number(r["delivered_mean"]) for r in points]
        c = [number(r["delivered_ci95"]) for r in points]
        ax.plot(t, m, label=arm)
        ax.fill_between(t, [a - b for a, b in zip(m, c)], [a + b for a, b in zip(m, c)], alpha=0.2)
    ax.set_xlabel("tick")
    ax.set_ylabel("units delivered (mean over seeds)")
    ax.set_title("lm_nav colony: food delivered over time")
    ax.grid(True, alpha=0.3)
    ax.legend(title="arm")
    return save(fig, out_dir, "colony_food.png")


def base_rows(summary):
    """The size sets: no variation, and the loss most rows share (the study's base loss)."""
    rows = [r for r in summary if r["vary_key"] == ""]
    losses = {}
    for r in rows:
        losses[r["loss"]] = losses.get(r["loss"], 0) + 1
    base = max(losses, key=losses.get) if losses else ""
    return [r for r in rows if r["loss"] == base], base


def plot_size(summary, out_dir):
    rows, _ = base_rows(summary)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for arm in arms_of(rows):
        points = sorted((int(r["foragers"]), number(r["throughput"]), number(r["throughput_ci95"]))
                        for r in rows if r["arm"] == arm)
        ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] for p in points], marker="o",
                    capsize=3, label=arm)
    ax.set_xscale("symlog", base=2, linthresh=1)
    ax.set_xlabel("foragers M (the other arms: as many robots)")
    ax.set_ylabel("food per 1000 ticks (95 % interval)")
    ax.set_title("lm_nav colony: throughput against colony size")
    ax.grid(True, alpha=0.3)
    ax.legend(title="arm")
    return save(fig, out_dir, "colony_size.png")


def plot_ratio(summary, out_dir):
    rows, _ = base_rows(summary)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for axis, column, title in ((top, "vs_oracle", "over the oracle"), (bottom, "vs_search", "over search")):
        for arm in arms_of(rows):
            if arm == column[3:]:
                continue
            points = sorted((int(r["foragers"]), number(r[column]), number(r[column + "_lo"]),
                             number(r[column + "_hi"])) for r in rows if r["arm"] == arm and r[column] != "")
            if not points:
                continue
            xs = [p[0] for p in points]
            ys = [p[1] for p in points]
            axis.errorbar(xs, ys, yerr=[[p[1] - p[2] for p in points], [p[3] - p[1] for p in points]], marker="o",
                          capsize=3, label=arm)
        axis.set_ylabel(f"throughput {title}")
        axis.grid(True, alpha=0.3)
        axis.legend(title="arm")
    top.axhline(0.5, color="grey", linestyle="--", linewidth=1)
    bottom.axhline(2.0, color="grey", linestyle="--", linewidth=1)
    bottom.axhline(1.0, color="black", linewidth=0.8)
    bottom.set_xscale("symlog", base=2, linthresh=1)
    bottom.set_xlabel("foragers M")
    top.set_title("lm_nav colony: ratios (95 % bootstrap intervals; dashed: the goals)")
    return save(fig, out_dir, "colony_ratio.png")


def plot_loss(summary, out_dir):
    rows = [r for r in summary if r["vary_key"] == "" and r["arm"] == "shared"]
    _, base = base_rows(summary)
    head = [r for r in rows if r["loss"] != base]
    if not head:
        return None
    size = head[0]["foragers"]
    points = sorted((number(r["loss"]), number(r["throughput"]), number(r["throughput_ci95"]))
                    for r in rows if r["foragers"] == size)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] for p in points], marker="o", capsize=3)
    ax.set_xlabel("share of frames lost or damaged, each way")
    ax.set_ylabel("food per 1000 ticks (95 % interval)")
    ax.set_title(f"lm_nav colony: the shared colony ({size} foragers) over a lossy link")
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    return save(fig, out_dir, "colony_loss.png")


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    study = argv[1]
    out_dir = argv[2] if len(argv) == 3 else study
    try:
        summary = read(os.path.join(study, "summary.csv"),
                       ["foragers", "loss", "vary_key", "arm", "throughput", "throughput_ci95", "vs_search",
                        "vs_search_lo", "vs_search_hi", "vs_oracle", "vs_oracle_lo", "vs_oracle_hi"])
        food = read(os.path.join(study, "food_over_time.csv"), ["arm", "tick", "delivered_mean", "delivered_ci95"])
    except (OSError, ValueError) as e:
        print(f"plot_colony: {e}", file=sys.stderr)
        return 2
    for path in (plot_food(food, out_dir), plot_size(summary, out_dir), plot_ratio(summary, out_dir),
                 plot_loss(summary, out_dir)):
        if path:
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
