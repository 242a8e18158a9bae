#!/usr/bin/env bash
# Kills the route store with SIGKILL again and again while clients store streams of routes
# through `store_route`, retrying each until it is acknowledged; then counts, from the files left
# on disk, the routes acknowledged, lost (acknowledged but not on disk) and duplicated (on disk
# more than once). 0 lost and 0 duplicated is the bar: the exit status is 1 otherwise.
#   scripts/store_crash_test.sh [--kills N] [--writers W] [--colony] [--dir DIR]
# (default 100 kills, 1 writer, a fresh temporary DIR). --writers runs W clients at once; --colony
# adds a colony run (lm_colony_sim, 2 scouts searching and 6 foragers) storing its routes beside
# them, and counts the routes it says it stored against the files of its run.
# Runs against its own master; needs the built workspace (LM_NAV_WS, default .ws) or LM_NAV_BIN.
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
kills=100
writers=1
colony=false
dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --kills) kills=$2; shift 2 ;;
    --writers) writers=$2; shift 2 ;;
    --colony) colony=true; shift ;;
    --dir) dir=$2; shift 2 ;;
    *) echo "usage: $0 [--kills N] [--writers W] [--colony] [--dir DIR]" >&2; exit 2 ;;
  esac
done
[[ "${kills}" =~ ^[0-9]+$ ]] || { echo "store_crash_test: --kills '${kills}': expected a whole number" >&2; exit 2; }
[[ "${writers}" =~ ^[1-9][0-9]?$ ]] || { echo "store_crash_test: --writers '${writers}': expected 1..99" >&2; exit 2; }
if [ -z "${LM_NAV_BIN:-}" ]; then
  set +u; source "${LM_NAV_WS:-${repo}/.ws}/devel/setup.bash"; set -u
  LM_NAV_BIN=${LM_NAV_WS:-${repo}/.ws}/devel/lib/lm_nav
fi
work=$(mktemp -d /tmp/lm_nav_store_crash.XXXXXX)
[ -n "${dir}" ] || dir=${work}/routes
mkdir -p "${dir}"

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "${p}" 2> /dev/null || true; done
  wait 2> /dev/null || true
}
trap cleanup EXIT

port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:${port}
rosmaster --core -p "${port}" > "${work}/master.log" 2>&1 &
pids+=($!)
/usr/bin/python3 -c '
import sys, time, rosgraph
for _ in range(200):
    if rosgraph.is_master_online():
        sys.exit(0)
    time.sleep(0.05)
sys.exit("store_crash_test: the master did not start")'

# Each client: routes crash/W/0, crash/W/1, ..., each retried until acknowledged, until told to stop.
clients=()
for ((w = 0; w < writers; ++w)); do
/usr/bin/python3 - "${work}" "${w}" > "${work}/client_${w}.log" 2>&1 <<'PY' &
import os, sys, time
import rospy
from lm_nav.msg import PackedRoute, RouteEntry
from lm_nav.srv import StoreRoute
work, writer = sys.argv[1], sys.argv[2]
rospy.init_node("store_crash_client", anonymous=True, disable_signals=True)
acked = open(os.path.join(work, "acked_%s.txt" % writer), "w")
i = 0
store = None
while True:
    route = PackedRoute(id="crash/%s/%d" % (writer, i), target_colour="food", raw_points=3, scout_steps=9)
    route.entries = [RouteEntry(first_step=1, first_dir=2, last_step=2, last_dir=3, colour="lm_%d" % i)]
    while True:
        try:
            if store is None:
                rospy.wait_for_service("/store_route", timeout=5)
                store = rospy.ServiceProxy("/store_route", StoreRoute, persistent=True)
            res = store(route)
            if res.stored:
                break
            print("not stored:", res.message, flush=True)
        except Exception as e:  # the store died under the call, or is not up yet: retry
            store = None
            time.sleep(0.01)
    acked.write("%s %s %d\n" % (route.id, res.id, res.duplicate))
    acked.flush()
    i += 1
    if os.path.exists(os.path.join(work, "stop")):
        break
    time.sleep(0.005)
PY
clients+=($!)
pids+=($!)
done

start_store() {
  "${LM_NAV_BIN}/lm_route_store" __name:=route_store _directory:="${dir}" >> "${work}/store.log" 2>&1 &
  store=$!
}
start_colony() {
  "${LM_NAV_BIN}/lm_colony_sim" __name:=colony _run_id:=crashrun _seed:=3 _scouts:=2 _foragers:=6 _ticks:=200000 \
    _scouts_idle:=search _rate:=2000 \
    _world:="home=5:5,target_min_distance=15,target_max_distance=30,sources=3,source_amount=100000" \
    > "${work}/colony.log" 2>&1 &
  colony_pid=$!
  pids+=(${colony_pid})
}
if ${colony}; then
  start_store  # the colony waits for the store's services before its first tick
  start_colony
  sleep 1
  kill -KILL "${store}" 2> /dev/null || true
  wait "${store}" 2> /dev/null || true
fi
for ((k = 0; k < kills; ++k)); do
  start_store
  sleep "$(/usr/bin/python3 -c 'import random; print(round(random.uniform(0.3, 1.0), 3))')"
  kill -KILL "${store}" 2> /dev/null || true
  wait "${store}" 2> /dev/null || true
done
start_store
pids+=(${store})
touch "${work}/stop"
for c in "${clients[@]}"; do
  wait "${c}" || { cat "${work}"/client_*.log; echo "store_crash_test: a client failed" >&2; exit 1; }
done
colony_stored=-1
if ${colony}; then
  # The colony says, as it stops, how many routes the store acknowledged.
  sleep 1
  kill -INT "${colony_pid}"
  wait "${colony_pid}" 2> /dev/null || true
  colony_stored=$(grep -o 'routes acknowledged so far: [0-9]*' "${work}/colony.log" | tail -1 | grep -o '[0-9]*$' || echo -1)
fi
kill -INT "${store}"
wait "${store}" 2> /dev/null || true

/usr/bin/python3 - "${work}" "${dir}" "${kills}" "${work}/store.log" "${writers}" "${colony_stored}" <<'PY'
import collections, glob, os, sys
import rosbag
work, dir, kills, store_log, writers, colony_stored = sys.argv[1:7]
colony_stored = int(colony_stored)
acked = set()
for path in glob.glob(os.path.join(work, "acked_*.txt")):
    acked |= set(line.split()[0] for line in open(path))
on_disk = collections.Counter()
for path in glob.glob(os.path.join(dir, "*.bag")):
    with rosbag.Bag(path) as bag:
        for _, msg, _ in bag.read_messages(topics=["route"]):
            on_disk[msg.id] += 1
colony_on_disk = sum(1 for i in on_disk if i.startswith("crashrun/"))
acked_colony = colony_stored if colony_stored >= 0 else 0
lost = len(acked - set(on_disk)) + max(0, acked_colony - colony_on_disk)
duplicated = sum(n - 1 for n in on_disk.values() if n > 1)
parts = len(glob.glob(os.path.join(dir, "*.part")))
log = open(store_log).read()
print("store_crash_test: %s kills, %s writers, acknowledged %d, lost %d, duplicated %d; interrupted writes "
      "completed %d, removed %d, left %d" % (kills, writers, len(acked) + acked_colony, lost, duplicated,
                                             log.count("completed as"),
                                             log.count(".part: an interrupted write, removed"), parts))
if colony_stored >= 0:
    print("store_crash_test: the colony's routes: acknowledged %d, on disk %d" % (colony_stored, colony_on_disk))
ok = lost == 0 and duplicated == 0 and parts == 0 and (colony_stored != 0)
sys.exit(0 if ok else 1)
PY
