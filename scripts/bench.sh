#!/usr/bin/env bash
# lm_nav benchmarks: the micro-benchmarks (Google Benchmark), the 2400-trial batch with one and
# two jobs, and lm_route pack on 10^7 raw triples. Prints each figure and its ratio to the stored
# baseline (bench/baseline.json); a ratio above 1 is faster than the baseline.
#   scripts/bench.sh                    measure and compare
#   scripts/bench.sh --update-baseline  measure, compare, then store these figures as the baseline
#                                       (replacing it, with the machine's load from uptime beside it)
#   scripts/bench.sh --quick            micro-benchmarks only
# LM_NAV_WS picks the catkin workspace whose tools are measured (default: <repo>/.ws).
# LM_NAV_BENCH_TRIALS sets the trials per kind of the batch (default 600: 2400 trials),
# LM_NAV_BENCH_SEED its first seed (default 1; builds before the corner-cell repair of the
# generator stop at seed 589 with status 2, so compare them from seed 601).
# Figures depend on the machine and its load: compare runs made on the same machine.
set -euo pipefail

export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${LM_NAV_WS:-${repo}/.ws}
bin=${ws}/devel/lib/lm_nav
baseline=${repo}/bench/baseline.json
update=0
quick=0
for a in "$@"; do
  case "$a" in
    --update-baseline) update=1 ;;
    --quick) quick=1 ;;
    *) echo "usage: $0 [--update-baseline] [--quick]" >&2; exit 2 ;;
  esac
done
if [ ! -x "${bin}/lm_experiment" ]; then
  echo "lm_nav: no tools in ${bin}: run 'bash scripts/run.sh build' first" >&2
  exit 2
fi

tmp=$(mktemp -d)
trap 'rm -rf "${tmp}"' EXIT
figures=${tmp}/figures.txt   # name value unit better(higher|lower)
: > "${figures}"

if [ -x "${bin}/lm_micro_benchmarks" ]; then
  echo "== micro-benchmarks"
  "${bin}/lm_micro_benchmarks" --benchmark_out="${tmp}/micro.json" --benchmark_out_format=json
  /usr/bin/python3 - "${tmp}/micro.json" >> "${figures}" <<'PY'
import json, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if "items_per_second" in b:
        print(b["name"].replace("/", "_"), b["items_per_second"], "items/s", "higher")
PY
else
  echo "(no lm_micro_benchmarks in ${bin}: micro-benchmarks skipped)"
fi

# Wall time and peak memory of one command, as "seconds kilobytes".
timed() {
  /usr/bin/time -f "%e %M" -o "${tmp}/time.txt" "$@" > /dev/null
  cat "${tmp}/time.txt"
}

if [ ${quick} -eq 0 ]; then
  trials=${LM_NAV_BENCH_TRIALS:-600}
  seed=${LM_NAV_BENCH_SEED:-1}
  for jobs in 1 2; do
    echo "== lm_experiment --trials ${trials} --seed ${seed} --jobs ${jobs} (4 kinds: $((4 * trials)) trials)"
    read -r s _ < <(timed "${bin}/lm_experiment" --trials ${trials} --seed ${seed} --jobs ${jobs} --quiet)
    echo "${s} s"
    echo "batch_${trials}x4_jobs${jobs} ${s} s lower" >> "${figures}"
  done
  echo "== lm_route pack on 10^7 raw triples (40 colours, seeded)"
  awk 'BEGIN { srand(1); split("R FR F FL L", d, " "); s = 0; print "step,direction,colour";
               for (i = 0; i < 10000000; i++) { if (rand() < 0.3) s += 1 + int(rand() * 2);
                 printf "%d,%s,lm_%02d\n", s, d[1 + int(rand() * 5)], int(rand() * 40) } }' > "${tmp}/triples.csv"
  read -r s kb < <(timed "${bin}/lm_route" pack "${tmp}/triples.csv")
  rm -f "${tmp}/triples.csv"
  echo "${s} s, peak ${kb} KB"
  echo "pack_1e7_triples_per_s $(/usr/bin/python3 -c "print(1e7 / max(${s}, 1e-3))") triples/s higher" >> "${figures}"
  echo "pack_1e7_peak_memory $((kb / 1024)) MB lower" >> "${figures}"
fi

echo
echo "== figures against ${baseline#"${repo}/"}"
/usr/bin/python3 - "${figures}" "${baseline}" "${update}" "$(uptime)" <<'PY'
import json, os, sys
figures_file, baseline_file, update, load = sys.argv[1], sys.argv[2], sys.argv[3] == "1", sys.argv[4]
figures = {}
for line in open(figures_file):
    name, value, unit, better = line.split()
    figures[name] = {"value": float(value), "unit": unit, "better": better}
base = json.load(open(baseline_file)) if os.path.exists(baseline_file) else {}
if "recorded" in base:
    print("baseline recorded with: " + base["recorded"]["uptime"])
print("%-34s %16s %10s %16s %8s" % ("figure", "now", "unit", "baseline", "ratio"))
for name, f in figures.items():
    b = base.get(name, {}).get("value")
    ratio = "-"
    if b:
        r = f["value"] / b if f["better"] == "higher" else b / max(f["value"], 1e-12)
        ratio = "%.2fx" % r
    print("%-34s %16.6g %10s %16s %8s" % (name, f["value"], f["unit"], "%.6g" % b if b else "-", ratio))
if update:
    base = dict(figures)
    base["recorded"] = {"uptime": load.strip()}
    with open(baseline_file + ".tmp", "w") as out:
        json.dump(base, out, indent=2, sort_keys=True)
        out.write("\n")
    os.replace(baseline_file + ".tmp", baseline_file)
    print("baseline updated: " + baseline_file)
PY
