#!/usr/bin/python3
"""The follower's goals in one command: runs the batches and prints every goal against its figure.

  scripts/check_goals.py --seed 100001 [--trials 500] [--sweep-trials 100] [--out DIR]

Runs lm_experiment (preset lm_nav, followers route,none,walk,replay) once on bounded and once on
toroidal worlds, with the far-target (target_distance=80-95) and slip=0.1 sweeps and the ablation
(--ablation), then reads the trials.csv, sweep.csv and report.txt files and prints, per Table 3
cell and topology, each goal with pass or fail, the ablation tables and where the route follower
searched (its search ticks by what lay ahead on its route), then re-runs each failed route trial
with lm_trial --trace and counts how it ended (lost on the way, at the route's last record without
the target in view, the target seen but not reached; --no-why skips it, --list-failures also
lists each failed trial with the lm_trial command that repeats it). --reuse reads an earlier
run's files in --out instead of running the batches (the failed trials are still re-run, with the
tools in --bin, unless --no-why). Exit status: 0 every goal met, 1 some goal missed, 2 bad
arguments or a failed run.

The goals (follower `route`, every cell of obstacles x landmarks x route class):
  success >= 99 %; lost share <= 10 % of the follower's ticks; step change (follower/scout steps)
  mean <= 100 % on medium and long routes, median <= 100 % on short ones; homing >= 99 %, scout and
  follower. Far targets (80-95 cells, bounded): route >= 95 %, none and walk at least FAR_GAP points
  below it. slip=0.1: route >= 95 %, replay at least SLIP_DROP points below its slip=0 figure.
"""
import argparse
import csv
import os
import shlex
import statistics
import subprocess
import sys
import tempfile

FOLLOWERS = ["route", "none", "walk", "replay"]
CLASSES = ["short", "medium", "long"]
FAR_GAP = 20.0  # "far below": at least this many points under route
SLIP_DROP = 5.0  # "falls": at least this many points under its own slip=0 figure


def die(message):
    print("check_goals: " + message, file=sys.stderr)
    sys.exit(2)


def run_batches(args, out):
    binary = os.path.join(args.bin, "lm_experiment")
    os.makedirs(out, exist_ok=True)
    for topo in ("bounded", "torus"):
        sweeps = "target_distance=80-95;slip=0.1" if topo == "bounded" else "slip=0.1"
        cmd = [binary, "--topology", topo, "--trials", str(args.trials), "--seed", str(args.seed),
               "--followers", ",".join(FOLLOWERS), "--preset", args.preset, "--sweep", sweeps,
               "--sweep-trials", str(args.sweep_trials), "--jobs", str(args.jobs), "--quiet", "--ablation",
               "--out", os.path.join(out, topo)]
        if args.params:
            cmd += ["--params", args.params]
        print("$ " + " ".join(cmd), flush=True)
        if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
            die("lm_experiment failed on " + topo)


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        die("cannot read %s: %s" % (path, e))


def cell_stats(rows):
    """Figures of the route follower over rows with a route (the scout found the target)."""
    rows = [r for r in rows if r["follower"] == "route" and r["scout_found"] == "1"]
    n = len(rows)
    ok = [r for r in rows if r["success"] == "1"]
    change = [100.0 * int(r["follower_steps"]) / max(1, int(r["scout_steps"])) for r in ok]
    ticks = sum(int(r["follower_steps"]) for r in rows)
    lost = sum(int(r["lost_ticks"]) for r in rows)
    return {
        "n": n,
        "fail": n - len(ok),
        "success": 100.0 * len(ok) / n if n else float("nan"),
        "lost": 100.0 * lost / ticks if ticks else 0.0,
        "mean": statistics.mean(change) if change else float("nan"),
        "median": statistics.median(change) if change else float("nan"),
        "scout_home": 100.0 * sum(r["scout_homed"] == "1" for r in rows) / n if n else float("nan"),
        "follower_home": 100.0 * sum(r["follower_homed"] == "1" for r in ok) / len(ok) if ok else float("nan"),
    }


def mark(ok):
    return "pass" if ok else "FAIL"


def check_topology(topo, rows, misses):
    print("\n== %s worlds (follower route)" % topo)
    print("%-32s %-6s %5s %5s %8s %6s %6s %6s %6s %6s %6s %6s" % (
        "cell", "route", "n", "fail", "success", "ok", "lost%", "ok", "steps%", "ok", "home%", "ok"))
    kinds = sorted({r["kind"] for r in rows})
    for kind in kinds:
        for c in CLASSES:
            s = cell_stats([r for r in rows if r["kind"] == kind and r["route_class"] == c])
            if s["n"] == 0:
                continue
            succ_ok = s["success"] >= 99.0
            lost_ok = s["lost"] <= 10.0
            step = s["median"] if c == "short" else s["mean"]
            step_ok = step <= 100.0
            home = min(s["scout_home"], s["follower_home"])
            home_ok = home >= 99.0
            steps_text = ("med %.0f (mean %.0f)" % (s["median"], s["mean"]) if c == "short" else
                          "mean %.0f (med %.0f)" % (s["mean"], s["median"]))
            print("%-32s %-6s %5d %5d %8.1f %6s %6.1f %6s %20s %4s %5.1f/%5.1f %s" % (
                kind, c, s["n"], s["fail"], s["success"], mark(succ_ok), s["lost"], mark(lost_ok), steps_text,
                mark(step_ok), s["scout_home"], s["follower_home"], mark(home_ok)))
            for name, ok in (("success", succ_ok), ("lost", lost_ok), ("steps", step_ok), ("homing", home_ok)):
                if not ok:
                    misses.append("%s %s %s: %s" % (topo, kind, c, name))
    s = cell_stats(rows)
    print("%-32s %-6s %5d %5d %8.1f %6s %6.1f %6s %20s %4s %5.1f/%5.1f" % (
        "all", "", s["n"], s["fail"], s["success"], "", s["lost"], "",
        "mean %.0f (med %.0f)" % (s["mean"], s["median"]), "", s["scout_home"], s["follower_home"]))


def followers_success(rows):
    out = {}
    for f in FOLLOWERS:
        sel = [r for r in rows if r["follower"] == f and r["scout_found"] == "1"]
        out[f] = 100.0 * sum(r["success"] == "1" for r in sel) / len(sel) if sel else float("nan")
    return out


def sweep_success(path, key, value):
    got = {}
    for r in read_csv(path):
        if r["key"] == key and r["value"] == value and r["kind"] == "all" and r["success_pct"]:
            got[r["follower"]] = float(r["success_pct"])
    return got


def check_sweeps(out, main_rows, misses):
    print("\n== the route carries the success (success %, all kinds)")
    print("%-28s %8s %8s %8s %8s  %s" % ("batch", *FOLLOWERS, "goal"))
    for topo in ("bounded", "torus"):
        base = followers_success(main_rows[topo])
        print("%-28s %8.1f %8.1f %8.1f %8.1f" % (topo + " (main batch)", *[base[f] for f in FOLLOWERS]))
    far = sweep_success(os.path.join(out, "bounded", "sweep.csv"), "target_distance", "80-95")
    ok = far.get("route", 0) >= 95.0 and all(far.get(f, 100) <= far.get("route", 0) - FAR_GAP for f in ("none", "walk"))
    print("%-28s %8.1f %8.1f %8.1f %8.1f  %s" % ("target_distance=80-95", *[far.get(f, float("nan")) for f in FOLLOWERS],
                                                 mark(ok)))
    if not ok:
        misses.append("far targets")
    for topo in ("bounded", "torus"):
        slip = sweep_success(os.path.join(out, topo, "sweep.csv"), "slip", "0.1")
        base = followers_success(main_rows[topo])
        ok = slip.get("route", 0) >= 95.0 and slip.get("replay", 100) <= base["replay"] - SLIP_DROP
        print("%-28s %8.1f %8.1f %8.1f %8.1f  %s" % ("slip=0.1 " + topo, *[slip.get(f, float("nan")) for f in FOLLOWERS],
                                                     mark(ok)))
        if not ok:
            misses.append("slip=0.1 " + topo)


def print_report_tables(out):
    """Every follower's figures (with its share of ticks off the scout's path), the ablation and where
    the route follower searched, as each topology's report has them."""
    texts = {}
    for topo in ("bounded", "torus"):
        path = os.path.join(out, topo, "report.txt")
        try:
            with open(path) as f:
                texts[topo] = f.read()
        except OSError as e:
            die("cannot read %s: %s" % (path, e))
    for heading in ("\nfollowers on the same worlds", "\nablation", "\nwhere the route follower searched"):
        for topo, text in texts.items():
            at = text.find(heading)
            if at >= 0:
                table = text[at + 1:].split("\n\n")[0]
                print("\n== %s: %s" % (topo, table))


FAILURES = ["on the way", "at the last record", "target seen"]


TARGET_SEEN = ("EndOfPath", "WallFollowL", "WallFollowR", "LookBack")  # each runs only on a target seen
ROUTE_BEHAVIOURS = ("MoveTo", "BypassLeft", "BypassRight")


def failure_kind(trace_rows, records):
    """How a failed route follower ended, from its own trace: it saw the target (a behaviour that runs
    only on a target in view or just seen drove a tick), or it acted on the route's last record
    without seeing it, or it was lost before getting there."""
    rows = [r for r in trace_rows if r["robot"] == "follower"]
    if any(r["automaton"] in TARGET_SEEN for r in rows):
        return FAILURES[2]
    # CurrPoint starts at 0: on a one-record route it is the last record before anything is seen.
    if any(r["automaton"] in ROUTE_BEHAVIOURS and int(r["current_point"]) >= records - 1 for r in rows):
        return FAILURES[1]
    return FAILURES[0]


def check_failures(args, main_rows, tmp):
    """Re-runs each failed route trial with lm_trial --trace (same seed, same trial) and counts how it
    ended, per topology and cell."""
    binary = os.path.join(args.bin, "lm_trial")
    print("\n== how the route follower failed (from each failed trial's trace, re-run with lm_trial)")
    print("%-8s %-34s %-6s %6s  %s" % ("topology", "cell", "route", "fails", "  ".join("%-18s" % f for f in FAILURES)))
    listed = []
    for topo in ("bounded", "torus"):
        totals = {f: 0 for f in FAILURES}
        failed = [r for r in main_rows[topo] if r["follower"] == "route" and r["scout_found"] == "1" and
                  r["success"] != "1"]
        cells = {}
        for r in failed:
            trace = os.path.join(tmp, "trace.csv")
            cmd = [binary, "--generate", "%s,topology=%s" % (r["kind"], topo), "--seed", r["seed"], "--preset",
                   args.preset]
            if args.params:
                cmd += ["--params", args.params]
            try:
                status = subprocess.run(cmd + ["--trace", trace], stdout=subprocess.DEVNULL).returncode
            except OSError as e:
                die("cannot run %s: %s" % (binary, e))
            if status != 1:
                why = "the follower reached the target" if status == 0 else "bad arguments or input"
                die("%s exited %d (%s): it does not repeat the batch's failure (seed %s, %s; the same --preset "
                    "and --params as the batch?)" % (" ".join(shlex.quote(a) for a in cmd), status, why, r["seed"],
                                                     r["kind"]))
            kind = failure_kind(read_csv(trace), int(r["packed_points"]))
            cells.setdefault((r["kind"], r["route_class"]), {f: 0 for f in FAILURES})[kind] += 1
            totals[kind] += 1
            listed.append("%-8s %-34s %-6s %-18s %s" % (topo, r["kind"], r["route_class"], kind,
                                                        " ".join(shlex.quote(a) for a in cmd)))
        for (kind, c), counts in sorted(cells.items(), key=lambda kv: (kv[0][0], CLASSES.index(kv[0][1]))):
            print("%-8s %-34s %-6s %6d  %s" % (topo, kind, c, sum(counts.values()),
                                               "  ".join("%-18d" % counts[f] for f in FAILURES)))
        print("%-8s %-34s %-6s %6d  %s" % (topo, "all", "", len(failed),
                                           "  ".join("%-18d" % totals[f] for f in FAILURES)))
    if args.list_failures and listed:
        print("\n== each failed route trial and the command that repeats it (add --png FILE or --trace FILE)")
        print("\n".join(listed))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, required=True, help="first seed (develop on one range, report on another)")
    ap.add_argument("--trials", type=int, default=500, help="trials per kind (default 500)")
    ap.add_argument("--sweep-trials", type=int, default=100, help="trials per kind for the sweeps (default 100)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--preset", default="lm_nav")
    ap.add_argument("--params", default="", help="extra trial parameters key=value,...")
    ap.add_argument("--bin", default=os.path.join(here, "..", ".ws", "devel", "lib", "lm_nav"))
    ap.add_argument("--out", default="/tmp/lm_nav_goals")
    ap.add_argument("--reuse", action="store_true",
                    help="read the batches' files already in --out instead of running them (the failed trials are "
                    "still re-run unless --no-why)")
    ap.add_argument("--no-why", action="store_true", help="skip re-running the failed trials for how they failed")
    ap.add_argument("--list-failures", action="store_true",
                    help="also list each failed route trial with the lm_trial command that repeats it")
    args = ap.parse_args()
    if args.trials < 1 or args.sweep_trials < 1 or args.seed < 0:
        ap.error("--trials and --sweep-trials must be >= 1, --seed >= 0")
    if not args.reuse:
        run_batches(args, args.out)
    misses = []
    main_rows = {}
    for topo in ("bounded", "torus"):
        main_rows[topo] = read_csv(os.path.join(args.out, topo, "trials.csv"))
        check_topology(topo, main_rows[topo], misses)
    check_sweeps(args.out, main_rows, misses)
    print_report_tables(args.out)
    if not args.no_why:
        with tempfile.TemporaryDirectory() as tmp:
            check_failures(args, main_rows, tmp)
    print("\n%d goal(s) missed%s" % (len(misses), ": " + "; ".join(misses) if misses else ""))
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(main())
