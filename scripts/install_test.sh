#!/usr/bin/env bash
# The install space works on its own: installs the workspace, checks that no installed binary has a
# source-tree path compiled in, then, from an unrelated directory and with only the install space
# sourced, runs the tools with the package's config files and a whole launch.
#   scripts/install_test.sh        (uses LM_NAV_WS, default .ws; installs into <ws>/install)
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${LM_NAV_WS:-${repo}/.ws}
fail() { echo "install_test: $*" >&2; exit 1; }

(cd "${ws}" && catkin_make install -DPYTHON_EXECUTABLE=/usr/bin/python3 > "${ws}/install.log" 2>&1) ||
  { tail -20 "${ws}/install.log"; fail "catkin_make install failed (log: ${ws}/install.log)"; }
prefix=${ws}/install
for f in "${prefix}"/lib/lm_nav/* "${prefix}"/lib/liblm_nav*.so; do
  for d in config src include test scripts; do
    if grep -q -a "${repo}/${d}" "${f}"; then fail "${f} has the source path ${repo}/${d} compiled in"; fi
  done
done

work=$(mktemp -d /tmp/lm_nav_install_test.XXXXXX)
cd "${work}"
# Only the install space: a clean environment, as on another machine.
env -i HOME="${work}" PATH=/usr/bin:/bin bash -c '
  set -eo pipefail
  source "$1/setup.bash"
  set -u
  share=$(rospack find lm_nav)
  case "${share}" in "$1"/*) ;; *) echo "install_test: lm_nav found at ${share}, not in the install space" >&2; exit 1 ;; esac
  lm=$1/lib/lm_nav
  "${lm}/lm_trial" --world "${share}/config/worlds/default.yaml" --seed 1 --preset paper --csv trial.csv > /dev/null || [ $? -eq 1 ]
  "${lm}/lm_experiment" --world "${share}/config/worlds/default.yaml" --trials 2 --quiet --out exp > /dev/null
  [ -s exp/trials.csv ] || { echo "install_test: lm_experiment wrote no trials.csv" >&2; exit 1; }
  port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind((\"127.0.0.1\", 0)); print(s.getsockname()[1])")
  export ROS_MASTER_URI=http://127.0.0.1:${port}
  timeout 120 roslaunch -p "${port}" lm_nav experiment.launch seed:=1 out:="${PWD}/ros.csv" \
    store_directory:="${PWD}/routes" > launch.log 2>&1 || { tail -20 launch.log; echo "install_test: the launch failed" >&2; exit 1; }
  "${lm}/lm_trial" --world "${share}/config/worlds/default.yaml" --seed 1 --csv headless.csv > /dev/null || [ $? -eq 1 ]
  cmp -s ros.csv headless.csv || { echo "install_test: the launch and lm_trial disagree" >&2; exit 1; }
  if grep -q "File system loop" launch.log; then echo "install_test: file system loop warnings" >&2; exit 1; fi
' _ "${prefix}"
echo "install_test: the install space runs the tools and experiment.launch from ${work}: ok"
rm -rf "${work}"
