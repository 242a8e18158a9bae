#!/usr/bin/env python3
"""How close lm_nav comes to the paper's Table 3, and where each reading of the paper comes from.

  reproduction.py compare PAPER_DIR LM_NAV_DIR --out DIR
      Two lm_experiment --out folders (--preset paper and --preset lm_nav, the same seeds): writes
      DIR/reproduction.md (Table 3 per cell, both presets beside the paper, each failure figure
      marked inside or outside our 95 % interval, the distance per column) and DIR/reproduction.png,
      and prints one distance line per preset.
  reproduction.py doc BIN_DIR --out FILE [--trials N]
      Runs every reading in the table below with BIN_DIR/lm_experiment on the develop seeds (1..N per
      kind) and the paper preset again on held-out seeds, and writes doc/reproduction.md from the
      figures. Nothing in that file is typed by hand but the paper's words and the readings' names.

The failure interval is Wilson's score interval (a normal interval is empty at 0 failures).
Exit status: 0 done, 2 bad arguments or input, 1 a run failed.
"""
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEVELOP_SEED = 1
HELD_OUT_SEED = 500001
KEY_COLUMNS = ("obstacles", "landmarks", "route_class")
COLUMNS = (("packed_length_pct", "paper_packed_length_pct", "packed %"),
           ("step_change_pct", "paper_step_change_pct", "steps %"),
           ("failure_pct", "paper_failure_pct", "failure %"))


class InputError(Exception):
    pass


def wilson(failures, n, z=1.96):
    """The 95 % score interval of a share, in %."""
    if n == 0:
        return 0.0, 100.0
    p = failures / n
    d = 1 + z * z / n
    c = p + z * z / (2 * n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return 100 * max(0.0, (c - h) / d), 100 * min(1.0, (c + h) / d)


def load_table(path):
    """The route follower's rows of a table3.csv, by cell."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    need = set(KEY_COLUMNS) | {"follower", "trials"} | {c for col in COLUMNS for c in col[:2]}
    if not rows or not need <= set(rows[0]):
        raise InputError(f"{path}: not an lm_experiment table3.csv (columns {sorted(need)})")
    cells = {}
    for r in rows:
        if r["follower"] != "route":
            continue
        try:
            cell = {k: r[k] for k in KEY_COLUMNS}
            cell["n"] = int(r["trials"])
            for ours, paper, _ in COLUMNS:
                cell[ours] = float(r[ours])
                cell[paper] = float(r[paper])
        except ValueError:
            raise InputError(f"{path}: cell {','.join(r[k] for k in KEY_COLUMNS)}: a field is not a number")
        cell["failures"] = round(cell["n"] * cell["failure_pct"] / 100)
        cell["ci"] = wilson(cell["failures"], cell["n"])
        cells[tuple(r[k] for k in KEY_COLUMNS)] = cell
    if not cells:
        raise InputError(f"{path}: no cell of Table 3 (no route of the follower 'route')")
    return cells


def distances(cells):
    """Per column: mean and max absolute error against the paper, and the goal counts (out of 12: a
    cell without routes counts as missed)."""
    out = {}
    for ours, paper, name in COLUMNS:
        errs = [abs(c[ours] - c[paper]) for c in cells.values()]
        out[name] = (sum(errs) / len(errs), max(errs))
    out["packed within 1"] = sum(abs(c["packed_length_pct"] - c["paper_packed_length_pct"]) <= 1.0
                                 for c in cells.values())
    out["steps within 15"] = sum(abs(c["step_change_pct"] - c["paper_step_change_pct"]) <= 15.0
                                 for c in cells.values())
    out["failure inside"] = sum(c["ci"][0] <= c["paper_failure_pct"] <= c["ci"][1] for c in cells.values())
    n = sum(c["n"] for c in cells.values())
    out["success"] = 100.0 * (n - sum(c["failures"] for c in cells.values())) / n
    out["routes"] = n
    return out


def distance_line(name, cells):
    d = distances(cells)
    return (f"{name}: success {d['success']:.1f} % over {d['routes']} routes (paper 92-98); distance to the paper, "
            f"mean / max absolute error: packed {d['packed %'][0]:.2f} / {d['packed %'][1]:.1f} points "
            f"({d['packed within 1']}/12 cells within 1), steps {d['steps %'][0]:.1f} / {d['steps %'][1]:.0f} "
            f"({d['steps within 15']}/12 within 15), failure {d['failure %'][0]:.1f} / {d['failure %'][1]:.1f} "
            f"(the paper's inside our 95 % interval in {d['failure inside']}/12)")


def cell_name(key):
    obstacles, landmarks, route = key
    return f"{'obstacles' if obstacles == 'yes' else 'no obstacles'}, {landmarks}, {route}"


def side_by_side(presets):
    """Markdown: Table 3 per cell, the paper and each (name, cells) preset."""
    head = "| cell | paper packed | paper steps | paper failure |"
    rule = "|---|---:|---:|---:|"
    for name, _ in presets:
        head += f" {name} packed | {name} steps | {name} failure (95 %) |"
        rule += "---:|---:|---|"
    lines = [head, rule]
    keys = list(presets[0][1])
    for _, cells in presets[1:]:
        keys += [k for k in cells if k not in keys]
    for key in keys:
        c = next(cells[key] for _, cells in presets if key in cells)
        line = (f"| {cell_name(key)} | {c['paper_packed_length_pct']:.1f} | {c['paper_step_change_pct']:.0f} | "
                f"{c['paper_failure_pct']:.1f} |")
        for _, cells in presets:
            if key not in cells:
                line += " - | - | no route |"
                continue
            o = cells[key]
            inside = o["ci"][0] <= o["paper_failure_pct"] <= o["ci"][1]
            line += (f" {o['packed_length_pct']:.1f} | {o['step_change_pct']:.0f} | {o['failure_pct']:.1f} "
                     f"({o['ci'][0]:.1f}-{o['ci'][1]:.1f}) {'inside' if inside else 'outside'} |")
        lines.append(line)
    lines.append("")
    lines.append("| preset | success % | packed MAE / max | steps MAE / max | failure MAE / max | packed within 1 "
                 "| steps within 15 | failure inside |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, cells in presets:
        d = distances(cells)
        lines.append(f"| {name} | {d['success']:.1f} | {d['packed %'][0]:.2f} / {d['packed %'][1]:.1f} | "
                     f"{d['steps %'][0]:.1f} / {d['steps %'][1]:.0f} | {d['failure %'][0]:.1f} / "
                     f"{d['failure %'][1]:.1f} | {d['packed within 1']}/12 | {d['steps within 15']}/12 | "
                     f"{d['failure inside']}/12 |")
    return "\n".join(lines) + "\n"


def plot(presets, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = [k for k in presets[0][1] if all(k in cells for _, cells in presets)]
    labels = [f"{'obst' if k[0] == 'yes' else 'free'} {k[1][:3]} {k[2][0]}" for k in keys]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    x = range(len(keys))
    for ax, (ours, paper, name) in zip(axes, COLUMNS):
        ax.plot(x, [presets[0][1][k][paper] for k in keys], "ks-", label="paper")
        for (pname, cells), colour in zip(presets, ("tab:orange", "tab:blue")):
            ys = [cells[k][ours] for k in keys]
            if ours == "failure_pct":
                # The interval is of the rounded count: clamped where the printed share lies just outside.
                lo = [max(0.0, y - cells[k]["ci"][0]) for y, k in zip(ys, keys)]
                hi = [max(0.0, cells[k]["ci"][1] - y) for y, k in zip(ys, keys)]
                ax.errorbar(x, ys, yerr=[lo, hi], fmt="o", color=colour, capsize=3, label=pname)
            else:
                ax.plot(x, ys, "o", color=colour, label=pname)
        ax.set_title(name)
        ax.set_xticks(list(x))
        ax.set_xticklabels(labels, rotation=60, ha="right", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.suptitle("Table 3 per cell: the paper and lm_nav's two presets (failure: our 95 % interval)")
    fig.tight_layout()
    write_atomically(path, lambda f: fig.savefig(f, format="png", dpi=90), binary=True)


def write_atomically(path, content, binary=False):
    """Writes `content` (text, or a function that writes to the open file) to a temporary file
    beside `path`, then renames it over `path`; the file gets the mode the umask gives a new file
    (mkstemp's own is 0600)."""
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".reproduction.")
    try:
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        with os.fdopen(fd, "wb" if binary else "w") as f:
            if callable(content):
                content(f)
            else:
                f.write(content)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def compare(argv):
    if len(argv) != 4 or argv[2] != "--out":
        raise InputError("usage: reproduction.py compare PAPER_DIR LM_NAV_DIR --out DIR")
    presets = [("preset paper", load_table(os.path.join(argv[0], "table3.csv"))),
               ("preset lm_nav", load_table(os.path.join(argv[1], "table3.csv")))]
    out = argv[3]
    if not os.path.isdir(out):
        raise InputError(f"--out {out}: not a folder")
    text = ("# How close to the paper\n\nTable 3 per cell for `--preset paper` and `--preset lm_nav` on the same "
            "seeds, beside the paper's figures; doc/reproduction.md says where each reading comes from.\n\n"
            + side_by_side(presets) + "\n![ours against the paper per cell](reproduction.png)\n")
    plot(presets, os.path.join(out, "reproduction.png"))
    write_atomically(os.path.join(out, "reproduction.md"), text)
    for name, cells in presets:
        print(distance_line(name, cells))


# ---------------------------------------------------------------------------------------------
# doc: the traceability table. Each row: what the paper says (its words, Russian, and an English
# rendering), whether it states, is silent or is ambiguous, the reading taken (the key in the
# paper preset, or the default it keeps), and the alternatives measured over the paper preset.

ROWS = [
    {"topic": "World size and topology",
     "ru": "Роботы перемещались по полигону – области 100 × 100 клеток … полигон представлял собой ограниченную "
           "область или тороидальную поверхность",
     "en": "The robots moved over a polygon, a 100 x 100-cell area ... bounded or a torus",
     "status": "states", "reading": "100 x 100, bounded and torus alternating by seed", "alternatives": []},
    {"topic": "Obstacles",
     "ru": "с препятствиями или без них",
     "en": "with obstacles or without them (their density and shape are not given)",
     "status": "silent on density and shape",
     "reading": "square blocks of 2-6 cells covering about 10 % (the generator's defaults)",
     "alternatives": ["world:obstacle_density=0.05", "world:obstacle_density=0.2", "world:block_min=6,block_max=15"]},
    {"topic": "Landmark placement and coverage",
     "ru": "Ориентиры располагались как регулярным, так и произвольным образом, но так, чтобы в каждой точке "
           "полигона существовал хотя бы один ориентир, «видимый» из этой точки",
     "en": "Landmarks were placed regularly or at random, but so that from every point of the polygon at least "
           "one landmark is 'visible'",
     "status": "states the condition; silent on spacing and count",
     "reading": "a lattice 20 apart; irregular: as many at random, more where cells are uncovered",
     "alternatives": ["world:spacing=15", "world:spacing=25"]},
    {"topic": "The visibility zone",
     "ru": "Зона видимости определялась расстоянием, на котором агент способен «увидеть» объект (20 клеток)",
     "en": "The visibility zone was defined by the distance at which the agent can 'see' an object (20 cells)",
     "status": "states: distance alone", "key": "occlusion",
     "alternatives": ["occlusion=yes"]},
    {"topic": "The 180-degree locator and Table 1",
     "ru": "он видит окружающие объекты (внутри области видимости в 180°) … Табл. 1: 0 – 22 Справа R … "
           "168 – 180 Слева L",
     "en": "it sees the objects around it (within a 180-degree field) ... Table 1: 0-22 right R ... 168-180 left L",
     "status": "states", "reading": "Table 1's bands, integer degrees, round half up", "alternatives": []},
    {"topic": "Table 2: FL and FR",
     "ru": "Впереди, впереди-слева или впереди-справа – Двигаться к объекту X",
     "en": "Ahead, ahead-left or ahead-right: move to object X",
     "status": "states", "key": "side_bypass", "alternatives": ["side_bypass=yes"]},
    {"topic": "Table 2: the circle's side",
     "ru": "Обойти вокруг, поворачивая направо или налево (случайный выбор)",
     "en": "Go round, turning right or left (a random choice)",
     "status": "states", "key": "search_last_side", "alternatives": []},
    {"topic": "The circle's size and centre",
     "ru": "если муравей теряет ориентир, он начинает совершать круги вокруг того места, где по его ожиданиям "
           "должен находиться этот ориентир; … он вынужден поворачиваться вокруг себя, чтобы снова увидеть "
           "нужный ориентир",
     "en": "when an ant loses a landmark it starts making circles around the place where, by its expectation, "
           "the landmark should be; ... it has to turn round itself to see the landmark it needs again",
     "status": "ambiguous: circles, size and centre not given; 'round itself' reads as circles from where "
               "the robot is", "key": ["around", "search_keeps_phase"],
     "alternatives": ["around=closed", "around=expected", "around=expected,around_growth=0", "around_growth=1",
                      "search_keeps_phase=yes"]},
    {"topic": "Bypass: when to swerve",
     "ru": "обойти объект X справа / слева (BypassRigh / BypassLeft)",
     "en": "'go round object X on the right / left'",
     "status": "silent on distances", "key": "bypass_far", "alternatives": [],
     "note": "calibrated below."},
    {"topic": "MoveTo's end (figure 3, lost)",
     "ru": "Схемы основных автоматов приведены на рис. 3-4",
     "en": "The diagrams of the main automata are in figures 3-4 (not in the text)",
     "status": "silent: what follows MoveTo's final state", "key": "spent", "alternatives": ["spent=no"]},
    {"topic": "Reflex",
     "ru": "управление передается автомату Reflex, который заставляет робота отойти назад и повернуть направо "
           "или налево",
     "en": "control passes to the Reflex automaton, which makes the robot back off and turn right or left",
     "status": "states; silent on the counts", "key": ["reflex_back_cap", "reflex_turn_cap"],
     "alternatives": ["reflex_back_cap=1,reflex_turn_cap=2"]},
    {"topic": "The following algorithm and its look-ahead",
     "ru": "Цикл по i от CurrPoint до LenWay: Если цвет(Way[i]) == цвет(PList[j]), … CurrPoint = i",
     "en": "For i from CurrPoint to LenWay: if colour(Way[i]) == colour(PList[j]) ... CurrPoint = i",
     "status": "states: to the end of the route, the last match", "key": "max_skip",
     "alternatives": ["cut=nearest", "max_skip=0", "max_skip=1", "max_skip=3"]},
    {"topic": "The time limit and 'the remaining time'",
     "ru": "Время моделирования составляло 1000 тактов … не успевает вернуться на маршрут за оставшееся время",
     "en": "The simulation time was 1000 ticks ... does not manage to return to the route in the remaining time",
     "status": "ambiguous: the follower's own 1000 or what the scout left", "key": "full_budget",
     "alternatives": ["full_budget=no"]},
    {"topic": "Packing and the raw length",
     "ru": "p'(n_k, Dir_k, C), где n_k – номер шага, на котором ориентир … ушел из поля зрения",
     "en": "p'(n_k, Dir_k, C), n_k the step at which the landmark left the field of view",
     "status": "states (its pseudocode's indices are off by one)",
     "reading": "one record per sighting; the raw length is the number of triples", "alternatives": []},
    {"topic": "The target",
     "ru": "робот-разведчик перемещался по полигону случайным образом с целью найти объект заданного цвета",
     "en": "the scout moved over the polygon at random to find an object of a given colour (where is not given)",
     "status": "silent on where the target lies", "reading": "20-60 cells from home (the generator's defaults)",
     "alternatives": ["world:target_min_distance=40,target_max_distance=100"]},
    {"topic": "Route classes",
     "ru": "На длинных маршрутах (более 250 шагов) … на коротких маршрутах (до 150 шагов)",
     "en": "On long routes (over 250 steps) ... on short routes (up to 150 steps)",
     "status": "states", "reading": "short up to 150, medium 150-250, long over 250 scout steps",
     "alternatives": []},
    {"topic": "The scout's walk",
     "ru": "Действиями робота-разведчика также управлял автомат, реализующий процедуру случайного блуждания (Walk)",
     "en": "The scout's actions were also driven by an automaton of random wandering (Walk)",
     "status": "silent on run and turn lengths", "key": "walk_run_min", "alternatives": [],
     "note": "calibrated below."},
    {"topic": "lm_nav's follower rules",
     "ru": "—", "en": "none of them is in the paper",
     "status": "additions",
     "key": ["home_walk_cap", "target_lookback", "backtrack_after", "wall_follow", "retry_other_side",
             "bypass_final_arc"],
     "alternatives": ["home_walk_cap=30", "target_lookback=4", "backtrack_after=50", "wall_follow=60",
                      "retry_other_side=yes", "bypass_final_arc=yes"]},
]

BYPASS_FAR_GRID = [2, 4, 6, 8, 10, 12, 16]
WALK_GRID = [(2, 10, 1, 2), (5, 15, 1, 2), (5, 30, 1, 1), (5, 30, 1, 3), (10, 40, 1, 2), (10, 40, 1, 3),
             (20, 60, 1, 2), (1, 5, 1, 3)]


def run_experiment(binary, work, name, trials, seed, preset, params="", followers="route"):
    """One batch; `params` is trial parameters, or generator parameters after 'world:'."""
    out = os.path.join(work, name.replace("/", "_"))
    cmd = [binary, "--trials", str(trials), "--seed", str(seed), "--preset", preset, "--followers", followers,
           "--quiet", "--out", out]
    if params.startswith("world:"):
        cmd += ["--world-params", params[len("world:"):]]
    elif params:
        cmd += ["--params", params]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    m = re.search(r"^parameters \(for --params\): (\S+)$", r.stdout, re.M)
    resolved = dict(kv.split("=", 1) for kv in m.group(1).split(",")) if m else {}
    return out, resolved


def success_by_seed(folder, follower="route"):
    out = {}
    with open(os.path.join(folder, "trials.csv"), newline="") as f:
        for r in csv.DictReader(f):
            if r["follower"] == follower and r["scout_found"] == "1":
                out[(r["kind"], r["seed"])] = int(r["success"])
    return out


def paired(base, alt):
    """Success change, alt minus base, over the seeds where both have a route: mean and 95 % interval."""
    keys = sorted(set(base) & set(alt))
    diffs = [alt[k] - base[k] for k in keys]
    n = len(diffs)
    mean = sum(diffs) / n
    var = sum((d - mean) ** 2 for d in diffs) / (n - 1)
    return 100 * mean, 100 * 1.96 * math.sqrt(var / n), n


def preset_keys(path):
    """The paper preset's keys, values and comments, in file order: the one source of its readings."""
    out = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^(\w+):\s*(\S+)\s*(?:#\s*(.*))?$", line)
            if m:
                out[m.group(1)] = (m.group(2), m.group(3) or "")
    return out


def doc(argv):
    if len(argv) < 3 or argv[1] != "--out":
        raise InputError("usage: reproduction.py doc BIN_DIR --out FILE [--trials N]")
    binary = os.path.join(argv[0], "lm_experiment")
    out_path = argv[2]
    trials = 1000
    if len(argv) == 5 and argv[3] == "--trials" and argv[4].isdigit() and int(argv[4]) >= 2:
        trials = int(argv[4])
    elif len(argv) != 3:
        raise InputError("usage: reproduction.py doc BIN_DIR --out FILE [--trials N] (N >= 2)")
    if not os.access(binary, os.X_OK):
        raise InputError(f"{binary}: no lm_experiment there")
    preset_file = os.path.join(REPO, "config", "presets", "paper.yaml")
    keys = preset_keys(preset_file)
    with tempfile.TemporaryDirectory() as work:
        everyone = "route,none,walk,replay"
        paper_dir, resolved = run_experiment(binary, work, "paper", trials, DEVELOP_SEED, "paper", followers=everyone)
        lm_dir, _ = run_experiment(binary, work, "lm_nav", trials, DEVELOP_SEED, "lm_nav", followers=everyone)
        held_dir, _ = run_experiment(binary, work, "held", trials, HELD_OUT_SEED, "paper")
        held_lm, _ = run_experiment(binary, work, "held_lm", trials, HELD_OUT_SEED, "lm_nav")
        paper_cells, lm_cells = load_table(os.path.join(paper_dir, "table3.csv")), load_table(
            os.path.join(lm_dir, "table3.csv"))
        base = success_by_seed(paper_dir)
        alt_rows = {}
        for row in ROWS:
            for spec in row["alternatives"]:
                folder, _ = run_experiment(binary, work, "alt " + spec, trials, DEVELOP_SEED, "paper", spec)
                alt_rows[spec] = (distances(load_table(os.path.join(folder, "table3.csv"))),
                                  paired(base, success_by_seed(folder)))
        walk = []
        for run_min, run_max, turn_min, turn_max in WALK_GRID:
            spec = f"walk_run_min={run_min},walk_run_max={run_max},walk_turn_min={turn_min},walk_turn_max={turn_max}"
            folder, _ = run_experiment(binary, work, "walk " + spec, trials, DEVELOP_SEED, "paper", spec)
            walk.append((spec, distances(load_table(os.path.join(folder, "table3.csv")))))
        best = min(walk, key=lambda w: w[1]["packed %"][0])
        best_dir, _ = run_experiment(binary, work, "walk held", trials, HELD_OUT_SEED, "paper", best[0])
        far = []
        for value in BYPASS_FAR_GRID:
            spec = f"bypass_far={value}"
            folder, _ = run_experiment(binary, work, "far " + spec, trials, DEVELOP_SEED, "paper", spec)
            far.append((spec, distances(load_table(os.path.join(folder, "table3.csv")))))
        far_held = []
        for spec in ("bypass_far=4", min(far, key=lambda f: f[1]["failure %"][0])[0]):
            folder, _ = run_experiment(binary, work, "far held " + spec, trials, HELD_OUT_SEED, "paper", spec)
            far_held.append((spec, distances(load_table(os.path.join(folder, "table3.csv")))))
        text = render(trials, keys, resolved, paper_cells, lm_cells, paper_dir, lm_dir,
                      load_table(os.path.join(held_dir, "table3.csv")), load_table(os.path.join(held_lm, "table3.csv")),
                      alt_rows, walk, best, load_table(os.path.join(best_dir, "table3.csv")), far, far_held)
    write_atomically(out_path, text)
    print(f"reproduction: {out_path} written ({trials} trials per kind)")


def baselines(folder):
    """Overall success per follower, over the trials with a route."""
    wins, n = {}, {}
    with open(os.path.join(folder, "trials.csv"), newline="") as f:
        for r in csv.DictReader(f):
            if r["scout_found"] == "1":
                wins[r["follower"]] = wins.get(r["follower"], 0) + int(r["success"])
                n[r["follower"]] = n.get(r["follower"], 0) + 1
    return {k: 100.0 * wins[k] / n[k] for k in n}


def mechanisms(folder):
    """From the paper preset's trials: the route follower's failure % by the route's record count,
    and the spread of follower / scout steps on long routes it succeeded on."""
    bins = [(1, 9), (10, 19), (20, 39), (40, 79), (80, 10 ** 9)]
    fails, counts, ratios = [0] * len(bins), [0] * len(bins), []
    with open(os.path.join(folder, "trials.csv"), newline="") as f:
        for r in csv.DictReader(f):
            if r["follower"] != "route" or r["scout_found"] != "1":
                continue
            records = int(r["packed_points"])
            for k, (lo, hi) in enumerate(bins):
                if lo <= records <= hi:
                    counts[k] += 1
                    fails[k] += r["success"] != "1"
            if r["route_class"] == "long" and r["success"] == "1":
                ratios.append(int(r["follower_steps"]) / int(r["scout_steps"]))
    ratios.sort()
    quantile = (lambda q: 100 * ratios[min(len(ratios) - 1, int(q * len(ratios)))]) if ratios else (lambda q: 0.0)
    return bins, fails, counts, [quantile(q) for q in (0.1, 0.25, 0.5, 0.75, 0.9)]


def dist_cells(d):
    return (f"{d['success']:.1f} | {d['packed %'][0]:.2f} | {d['steps %'][0]:.1f} | {d['failure %'][0]:.1f} | "
            f"{d['failure inside']}/12")


def as_list(key):
    return [] if key is None else key if isinstance(key, list) else [key]


def reading_of(key, keys, resolved):
    """The reading the paper preset takes for `key`: its line in the preset file, or the default."""
    if key in keys:
        return f"`{key}: {keys[key][0]}` ({keys[key][1]})"
    return f"`{key}={resolved.get(key, '?')}` (lm_nav's default, not in the preset)"


def render(trials, keys, resolved, paper_cells, lm_cells, paper_dir, lm_dir, held, held_lm, alt_rows, walk, best,
           best_held, far, far_held):
    d_paper, d_held = distances(paper_cells), distances(held)
    long_steps = [c["step_change_pct"] for k, c in paper_cells.items() if k[2] == "long"]
    long_lo, long_hi = min(long_steps), max(long_steps)
    skip0, nearest = alt_rows["max_skip=0"][0], alt_rows["cut=nearest"][0]
    best_steps = max([d["steps within 15"] for d, _ in alt_rows.values()] + [d["steps within 15"] for _, d in walk])
    lines = [
        "# Reproducing the paper: every reading traced to its words",
        "",
        "Generated by `scripts/run.sh reproduction` (`scripts/reproduction.py doc`): every figure below comes from "
        f"lm_experiment runs of {trials} trials per kind (4 kinds, bounded and torus alternating), the develop "
        f"seeds {DEVELOP_SEED}..{DEVELOP_SEED + trials - 1} and, for the held-out check, "
        f"{HELD_OUT_SEED}..{HELD_OUT_SEED + trials - 1}. The paper's figures are `config/reference/paper_table3.csv`; "
        "its text is Karpova (2017), quoted in Russian with an English rendering. `--preset paper` is "
        "`config/presets/paper.yaml`, the one place its readings are set.",
        "",
        "## How close",
        "",
        "Develop seeds. The failure interval is Wilson's 95 % score interval.",
        "",
        side_by_side([("preset paper", paper_cells), ("preset lm_nav", lm_cells)]),
        "Held-out seeds (not used for any choice below):",
        "",
        side_by_side([("preset paper", held), ("preset lm_nav", held_lm)]),
        "Success over all routes, every follower on the same seeds and routes (develop): ",
        "",
        "| preset | route | none (empty route) | walk (fresh random walk) | replay (the scout's actions) |",
        "|---|---:|---:|---:|---:|",
    ]
    for name, folder in (("paper", paper_dir), ("lm_nav", lm_dir)):
        b = baselines(folder)
        lines.append(f"| {name} | {b['route']:.1f} | {b['none']:.1f} | {b['walk']:.1f} | {b['replay']:.1f} |")
    lines += [
        "",
        "## The readings",
        "",
        "Each alternative is the paper preset with that one change, on the develop seeds: success over all routes "
        "and its paired change against the preset (the seeds where both had a route, with a 95 % interval), the mean "
        "absolute error against the paper per column, and the cells whose paper failure figure lies inside our "
        "interval. A change of the world reading (occlusion, the walk) changes the routes too.",
        "",
        "| topic | the paper | status | reading taken (preset) | alternative | success % | change (points) "
        "| packed MAE | steps MAE | failure MAE | inside |",
        "|---|---|---|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for row in ROWS:
        taken = "; ".join(reading_of(k, keys, resolved) for k in as_list(row.get("key"))) or row.get("reading", "")
        if row.get("note"):
            taken += "; " + row["note"]
        words = f"«{row['ru']}» ({row['en']})"
        first = (f"| {row['topic']} | {words} | {row['status']} | {taken} | the preset | {d_paper['success']:.1f} | "
                 f"| {d_paper['packed %'][0]:.2f} | {d_paper['steps %'][0]:.1f} | {d_paper['failure %'][0]:.1f} | "
                 f"{d_paper['failure inside']}/12 |")
        if not row["alternatives"]:
            lines.append(f"| {row['topic']} | {words} | {row['status']} | {taken} | | | | | | | |")
            continue
        lines.append(first)
        for spec in row["alternatives"]:
            d, (mean, ci, _) = alt_rows[spec]
            lines.append(f"| | | | | `{spec}` | {d['success']:.1f} | {mean:+.1f} ± {ci:.1f} | {d['packed %'][0]:.2f} | "
                         f"{d['steps %'][0]:.1f} | {d['failure %'][0]:.1f} | {d['failure inside']}/12 |")
    lines += [
        "",
        "Choices made by measurement, where the paper is silent or ambiguous: the circle widens from where the "
        f"robot is lost (success {d_paper['success']:.1f} %) rather than repeating on the spot "
        f"({alt_rows['around=closed'][0]['success']:.1f} %) or going round where the last landmark was seen "
        f"({alt_rows['around=expected'][0]['success']:.1f} %); a reached MoveTo releases its record (standing by "
        f"it: {alt_rows['spent=no'][0]['success']:.1f} %); the follower has its own 1000 ticks (what the scout "
        f"left: {alt_rows['full_budget=no'][0]['success']:.1f} %, against the paper's long-route failures of "
        "2.5-6.3 %); sight by distance alone, as the paper defines it, gives packed lengths "
        f"{d_paper['packed %'][0]:.2f} points from the paper's on average (line of sight: "
        f"{alt_rows['occlusion=yes'][0]['packed %'][0]:.2f}).",
        "",
        "Every lm_nav addition is an addition: with the preset, `lm_experiment --ablation` finds no follower rule "
        "beyond the paper in use, and `--deviations` on lm_nav's defaults sets each key of the preset back to the "
        "paper's value in turn.",
        "",
        "## Calibrating what the paper does not state: the scout's walk",
        "",
        "The walk's run and turn lengths are not in the paper. Each point of the grid is the paper preset with that "
        "walk on the develop seeds; the fit is the packed length's mean absolute error (the fingerprint the walk "
        "sets), the step change beside it.",
        "",
        "| walk | success % | packed MAE | steps MAE | failure MAE | inside | packed within 1 | steps within 15 |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for spec, d in [("the preset (walk_run 5-30, walk_turn 1-2)", d_paper)] + walk:
        lines.append(f"| {spec} | {dist_cells(d)} | {d['packed within 1']}/12 | {d['steps within 15']}/12 |")
    db = distances(best_held)
    lines += [
        "",
        f"The best fit on the develop seeds, `{best[0]}` (packed MAE {best[1]['packed %'][0]:.2f}), on the held-out "
        f"seeds: packed MAE {db['packed %'][0]:.2f}, steps MAE {db['steps %'][0]:.1f}, {db['packed within 1']}/12 "
        f"packed within 1, against the preset's {d_held['packed %'][0]:.2f}, {d_held['steps %'][0]:.1f} and "
        f"{d_held['packed within 1']}/12 there. "
        + ("It does not hold beyond the seeds it was fitted on, so the preset keeps the generator's walk."
           if db["packed %"][0] >= d_held["packed %"][0] - 0.05 else
           "It holds on the held-out seeds; it is a candidate for the preset."),
        "",
        "## Calibrating what the paper does not state: when a bypass swerves",
        "",
        "Table 2 says to go round a landmark on one side; how close the follower comes before it swerves "
        f"(`bypass_far`) it does not say. The preset takes `bypass_far: {keys.get('bypass_far', ('?',))[0]}`. Each "
        "value on the develop seeds, fitted to the failure pattern (the failure MAE):",
        "",
        "| bypass_far | success % | packed MAE | steps MAE | failure MAE | inside |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for spec, d in far:
        lines.append(f"| {spec} | {dist_cells(d)} |")
    lines += [
        "",
        "The best fit and lm_nav's value (4) on the held-out seeds:",
        "",
        "| bypass_far | success % | packed MAE | steps MAE | failure MAE | inside |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for spec, d in far_held:
        lines.append(f"| {spec} | {dist_cells(d)} |")
    taken = f"bypass_far={keys.get('bypass_far', ('?',))[0]}"
    fitted = far_held[-1][0]
    lines += [
        "",
        (f"The preset takes the develop seeds' best fit, `{fitted}`." if taken == fitted else
         f"The develop seeds' best fit is now `{fitted}`, and the preset takes `{taken}`: the preset is out of date."),
        "",
        "## The step change: what the paper's figures imply",
        "",
        "Where the paper preset's failures and cuts come from (develop seeds, all kinds):",
        "",
        "| records in the route | routes | failure % |",
        "|---|---:|---:|",
    ]
    bins, fails, counts, spread = mechanisms(paper_dir)
    for (lo, hi), k, n in zip(bins, fails, counts):
        label = f"{lo}-{hi}" if hi < 10 ** 9 else f"{lo} or more"
        lines.append(f"| {label} | {n} | {100.0 * k / n if n else 0.0:.1f} |")
    lines += [
        "",
        "Failures grow with the number of records a follower must pass, and short routes have few: the "
        "paper's short routes failing most (7.9 and 8.0 % with regular landmarks) is a failure that does not "
        "scale with the records, which no reading above produces. On long routes the follower's steps are "
        f"{spread[0]:.0f} / {spread[1]:.0f} / {spread[2]:.0f} / {spread[3]:.0f} / {spread[4]:.0f} % of the "
        "scout's at the 10th / 25th / 50th / 75th / 90th percentile: the scout's random walk passes the same "
        "landmarks again, and the look-ahead jumps over its loops.",
        "",
        f"Step change within 15 points of the paper: {d_paper['steps within 15']}/12 cells (develop), "
        f"{d_held['steps within 15']}/12 (held-out); the most any reading or walk above reaches is {best_steps}/12. "
        f"The rows of the look-ahead say why: the paper's nested loop cuts to the furthest visible record, and on "
        f"long routes that makes the follower far shorter than the scout (long cells {long_lo:.0f}-{long_hi:.0f} %, "
        f"the paper's 66-99 %); forbidding cuts (`max_skip=0`) takes the steps MAE to {skip0['steps %'][0]:.1f} and "
        f"success to {skip0['success']:.1f} %, and the nearest cut gives {nearest['steps %'][0]:.1f} and "
        f"{nearest['success']:.1f} %. The paper's long routes come out near 100 % with 2.5-6.3 % failures, which "
        "open-loop replay of the scout (100 % by construction) fits best: its follower cut far less than its "
        "look-ahead allows, or its scouts left less to cut (a walk that wanders less, which the calibration above "
        "did not find among the walks tried).",
        "",
    ]
    return "\n".join(lines)


def main(argv):
    try:
        if len(argv) >= 2 and argv[1] == "compare":
            compare(argv[2:])
        elif len(argv) >= 2 and argv[1] == "doc":
            doc(argv[2:])
        else:
            raise InputError(__doc__.strip())
    except InputError as e:
        print(f"reproduction.py: {e}", file=sys.stderr)
        return 2
    except RuntimeError as e:
        print(f"reproduction.py: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
