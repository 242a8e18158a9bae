#!/usr/bin/env bash
# rviz seen working: runs experiment.launch with rviz (config/lm_nav.rviz) under a virtual X server,
# takes a screenshot of the screen while the follower repeats the route, and checks that it shows the
# map (its free-cell grey), the scout's path (orange) and the follower's (blue), the rings under the
# route's landmarks (yellow) and under the follower's current record (magenta), and the nest (teal).
# With --colony it runs colony.launch (config/lm_nav_colony.rviz) instead and, once food has come
# home, checks the map, the food (orange diamonds), the foragers (blue) and the scouts (gold).
# Skips, saying so, only when no display server can start.
#   scripts/rviz_test.sh [--colony] [--picture FILE]   (the workspace must be built and sourced)
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}

picture=""
mode=experiment
while [ $# -gt 0 ]; do
  case "$1" in
    --picture) picture=${2:?--picture needs a file}; shift 2 ;;
    --colony) mode=colony; shift ;;
    *) echo "rviz test: unknown argument '$1' (expected --colony, --picture FILE)"; exit 2 ;;
  esac
done
for tool in rviz xvfb-run import convert roslaunch; do
  command -v "${tool}" > /dev/null || { echo "rviz test: '${tool}' is not installed (scripts/run.sh installs it)"; exit 1; }
done
if ! xvfb_err=$(xvfb-run -a true 2>&1); then
  echo "rviz test: skipped: no display server could start (xvfb-run: ${xvfb_err:-no message})"
  exit 0
fi

tmp=$(mktemp -d /tmp/lm_nav_rviz.XXXXXX)
[ -n "${LM_NAV_KEEP_RVIZ_TMP:-}" ] || trap 'rm -rf "${tmp}"' EXIT
shot="${tmp}/shot.png"
# A master of its own, on a port no other run is likely to hold.
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI=http://localhost:${port}

# Pixels near each colour in a screenshot, from its histogram; passes when the map (its free-cell
# grey), the scout's path (orange) and the follower's (blue) all show.
cat > "${tmp}/check.sh" <<'CHECK'
shot=$1
mode=$2
count() {
  convert "${shot}" -format %c histogram:info:- | tr '(),:' '    ' |
    awk -v r="$1" -v g="$2" -v b="$3" -v tol="$4" \
      'function d(x, y) { return x > y ? x - y : y - x }
       { if (d($2, r) <= tol && d($3, g) <= tol && d($4, b) <= tol) n += $1 } END { print n + 0 }'
}
total=$((1280 * 800))
map=$(count 172 172 172 6)
if [ "${mode}" = colony ]; then
  # Each colour has a channel at 255, which no generated landmark's has (theirs stop at 230).
  food=$(count 255 140 0 10)
  foragers=$(count 20 80 255 10)
  scouts=$(count 255 210 0 10)
  nest=$(count 0 170 170 40)
  echo "rviz test (colony): ${map} map pixels of ${total}, ${food} food, ${foragers} foragers, ${scouts} scouts, ${nest} nest"
  status=0
  [ $((map * 10)) -ge ${total} ] || { echo "rviz test: FAILED: the map is not on the screen"; status=1; }
  # A source's diamond is about 130 pixels, a robot's disc about 45.
  [ "${food}" -ge 200 ] || { echo "rviz test: FAILED: the food is not on the screen"; status=1; }
  [ "${foragers}" -ge 90 ] || { echo "rviz test: FAILED: the foragers are not on the screen"; status=1; }
  [ "${scouts}" -ge 20 ] || { echo "rviz test: FAILED: no scout on the screen"; status=1; }
  [ "${nest}" -ge 400 ] || { echo "rviz test: FAILED: the nest is not on the screen"; status=1; }
  exit ${status}
fi
scout=$(count 240 140 20 40)
follower=$(count 30 90 230 40)
route=$(count 255 215 0 40)
current=$(count 230 0 230 40)
nest=$(count 0 170 170 40)
echo "rviz test: ${map} map pixels of ${total}, ${scout} scout path, ${follower} follower path," \
  "${route} route rings, ${current} current record, ${nest} nest"
status=0
[ $((map * 10)) -ge ${total} ] || { echo "rviz test: FAILED: the map is not on the screen"; status=1; }
[ "${scout}" -ge 50 ] || { echo "rviz test: FAILED: no scout path on the screen"; status=1; }
[ "${follower}" -ge 20 ] || { echo "rviz test: FAILED: no follower path on the screen"; status=1; }
# Above what landmarks of these colours would give (a landmark is about 90 pixels, a route ring
# about 300, the current record's about 900).
[ "${route}" -ge 600 ] || { echo "rviz test: FAILED: the route's landmarks are not marked"; status=1; }
[ "${current}" -ge 450 ] || { echo "rviz test: FAILED: the follower's current record is not marked"; status=1; }
[ "${nest}" -ge 400 ] || { echo "rviz test: FAILED: the nest is not on the screen"; status=1; }
exit ${status}
CHECK

if [ "${mode}" = colony ]; then
  # The colony's first delivery (about 11 s in at 50 ticks a second): the foragers are out on the route.
  launch="colony.launch rviz:=true seed:=3"
  started="timeout 60 rostopic echo -n 1 /colony/deliveries > ${tmp}/started.txt 2>&1"
  started_says="tick:"
else
  launch="experiment.launch rviz:=true exit_when_over:=false seed:=1 step_delay:=0.01"
  started="timeout 60 rostopic echo -n 1 /follower/status > ${tmp}/started.txt 2>&1"
  started_says="robot: \"follower\""
fi
cat > "${tmp}/inner.sh" <<INNER
set -u
roslaunch -p ${port} lm_nav ${launch} store_directory:=${tmp}/routes > ${tmp}/launch.log 2>&1 &
pid=\$!
# rviz is connected once the run starts (it waits for rviz); shoot once the follower (the foragers)
# are out, again every second until the screen shows everything (rviz draws late on a busy machine).
for _ in \$(seq 150); do rosparam get /run_id > /dev/null 2>&1 && break; sleep 0.2; done
${started}
sleep 2.5
# On a loaded machine (the sanitized build runs beside this in the suite) rviz's software GL has
# been seen to draw its first frame more than 30 s late.
deadline=\$((\$(date +%s) + 90))
while :; do
  import -window root ${tmp}/next.png && mv ${tmp}/next.png ${shot}
  bash ${tmp}/check.sh ${shot} ${mode} > ${tmp}/check.txt 2> ${tmp}/check.err && break
  [ \$(date +%s) -lt \$deadline ] || break
  sleep 1
done
kill -INT \$pid
wait \$pid
INNER
start=$(date +%s)
# Its worst case: 30 s for the master, 60 for the follower (the first delivery), 2.5 + 90 of shots,
# the shutdown.
rc=0
timeout 240 xvfb-run -a -s "-screen 0 1280x800x24" bash "${tmp}/inner.sh" || rc=$?
[ ${rc} -ne 124 ] || echo "rviz test: the run took more than 240 s and was stopped"
if [ ! -s "${shot}" ]; then
  tail -30 "${tmp}/launch.log"; echo "rviz test: FAILED: no screenshot"; exit 1
fi
if ! grep -q "${started_says}" "${tmp}/started.txt"; then
  tail -30 "${tmp}/launch.log"
  echo "rviz test: FAILED: the run did not get that far (${mode}: no '${started_says}')"
  exit 1
fi
status=0
bash "${tmp}/check.sh" "${shot}" "${mode}" > "${tmp}/check.txt" 2> "${tmp}/check.err" || status=1
cat "${tmp}/check.err"
sed "1s/\$/ ($(( $(date +%s) - start )) s)/" "${tmp}/check.txt"
if [ -n "${picture}" ]; then cp "${shot}" "${picture}"; fi
[ ${status} -eq 0 ] && echo "rviz test: passed"
exit ${status}
