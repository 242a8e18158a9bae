#!/usr/bin/env bash
# lm_nav set-up and run: installs what is missing (Debian packages), builds the catkin workspace,
# then runs the main job or the test suite.
#   scripts/run.sh main    a full experiment on the built-in default world
#   scripts/run.sh test    the whole test suite (gtest + rostest), with a summary
#   scripts/run.sh build   install and build only
#   scripts/run.sh fuzz    every parser's fuzz run, 10^6 executions each (scripts/fuzz.sh)
#   scripts/run.sh reproduction   doc/reproduction.md from its runs (scripts/reproduction.py doc)
set -euo pipefail

# ROS on Debian needs the system Python, not a pyenv one earlier on PATH.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${LM_NAV_WS:-${repo}/.ws}
jobs=${LM_NAV_JOBS:-$(nproc)}

packages=(
  build-essential cmake ros-base-dev catkin python3-catkin-pkg python3-rospkg python3-rostest
  python3-rosbag librosbag-dev libtf2-ros-dev libopencv-dev libeigen3-dev libgtest-dev
  libyaml-cpp-dev catkin-lint clang-format ros-message-generation libstd-msgs-dev libnav-msgs-dev
  libstd-srvs-dev libgeometry-msgs-dev libvisualization-msgs-dev libros-rosgraph-msgs-dev librostest-dev python3-roslaunch
  python3-rosmaster python3-rostopic rosbash libbenchmark-dev python3-matplotlib libcli11-dev parallel
  rviz xvfb xauth imagemagick libnodelet-dev libnodeletlib-dev libnodeletlib-tools pluginlib-dev
  libimage-transport-dev libsensor-msgs-dev python3-sensor-msgs
  python3-nav-msgs python3-tf2-msgs python3-geometry-msgs python3-visualization-msgs python3-tf2-ros python3-std-srvs
  python3-rosgraph-msgs python3-rosservice python3-rosnode tf2-tools tf-tools
)
# Only the fuzz builds (scripts/fuzz.sh: test and fuzz) need clang and its fuzzer runtime.
fuzz_packages=(clang libclang-rt-14-dev)

install_deps() {
  local missing=()
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return
  fi
  echo "lm_nav: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The package in a workspace's source space: a directory of links to the repository's entries, not
# one link to the repository. The workspace may sit inside the repository (.ws/), and a link to
# the repository would put the package inside itself: rosrun walks the package with find -L and
# printed "File system loop detected" at every call. Entries that hold the workspace are left out.
link_package() {
  local pkg="$1/src/lm_nav"
  mkdir -p "$1/src"
  [ -L "${pkg}" ] && rm "${pkg}"
  mkdir -p "${pkg}"
  local real_ws entry name
  real_ws=$(realpath -m "$1")
  for entry in "${pkg}"/* "${pkg}"/.[!.]*; do   # entries the repository no longer has
    if [ -L "${entry}" ] || [ -f "${entry}" ]; then
      [ -e "${repo}/$(basename "${entry}")" ] || rm -f "${entry}"
    fi
  done
  for entry in "${repo}"/* "${repo}"/.[!.]*; do
    [ -e "${entry}" ] || continue
    name=$(basename "${entry}")
    [ "${name}" = .git ] && continue
    case "${real_ws}/" in "$(realpath "${entry}")/"*) continue ;; esac
    if [ "${name}" = package.xml ]; then
      # Installed by catkin, which would install a symbolic link as one into the source tree: a
      # hard link (a copy across file systems), made again at every build.
      rm -f "${pkg}/${name}"
      ln "${entry}" "${pkg}/${name}" 2> /dev/null || cp -p "${entry}" "${pkg}/${name}"
    else
      ln -sfn "${entry}" "${pkg}/${name}"
    fi
  done
}

build() {
  link_package "${ws}"
  (cd "${ws}" && catkin_make -j"${jobs}" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
    > "${ws}/build.log" 2>&1) || { tail -50 "${ws}/build.log"; echo "lm_nav: build failed (log: ${ws}/build.log)"; exit 1; }
  echo "lm_nav: built in ${ws}"
}

# Compiler warnings are errors for the test suite (sources recompiled in this build only).
check_warnings() {
  if cat "${ws}/build.log" "${ws}/test.log" 2>/dev/null | grep -q "warning:"; then
    cat "${ws}/build.log" "${ws}/test.log" | grep -A3 "warning:" | head -40
    echo "lm_nav: the build has compiler warnings"
    return 1
  fi
}

bin() {
  echo "${ws}/devel/lib/lm_nav/$1"
}

run_main() {
  local out=${LM_NAV_OUT:-${repo}/out}
  local world="${repo}/config/worlds/default.yaml"
  local trials=${LM_NAV_TRIALS:-500}
  local sweep_trials=${LM_NAV_SWEEP_TRIALS:-40}
  local followers=route,none,walk,replay
  local sweeps="target_distance=20-40,40-60,60-80,80-95;obstacle_density=0.025,0.05,0.1;slip=0,0.05,0.1,0.2"
  sweeps+=";view_range=10,15,20"
  mkdir -p "${out}"
  echo "== the default world"
  "$(bin lm_world)" show "${world}" --png "${out}/default_world.png"
  echo
  echo "== one trial on the default world (seed 1), the method and its baselines"
  local rc=0
  "$(bin lm_trial)" --world "${world}" --seed 1 --followers "${followers}" --png "${out}/default_trial.png" \
    --csv "${out}/default_trial.csv" --trace "${out}/default_trial_trace.csv" || rc=$?
  [ ${rc} -le 1 ] || exit ${rc}   # 1 only says the follower missed the target
  echo "picture: ${out}/default_trial.png"
  echo
  echo "== ${trials} seeded trials on the default world, every follower on the same seeds"
  "$(bin lm_experiment)" --world "${world}" --trials "${trials}" --followers "${followers}" --quiet \
    --out "${out}/default_world_experiment" | sed -n '/^followers on the same/,/^as blind as a follower/p'
  echo
  echo "== the paper's experiment: ${trials} seeded trials on each kind of generated world, every follower,"
  echo "   each deviation from the paper, and sweeps (${sweep_trials} trials per kind and value)"
  "$(bin lm_experiment)" --trials "${trials}" --followers "${followers}" --deviations --sweep "${sweeps}" \
    --sweep-trials "${sweep_trials}" --quiet --out "${out}/experiment"
  /usr/bin/python3 "${repo}/scripts/plot_sweep.py" "${out}/experiment/sweep.csv" "${out}/experiment"
  echo "report: ${out}/experiment/report.md"
  echo
  echo "== the paper's method read faithfully (--preset paper, its worlds): ${trials} trials per kind, the same seeds"
  "$(bin lm_experiment)" --trials "${trials}" --followers "${followers}" --preset paper --quiet \
    --out "${out}/paper_experiment" | awk '!done && /^kind .* routes +lost +success/ {on = 1} on {print} on && /^all / {on = 0; done = 1}'
  echo
  echo "== how close each preset comes to the paper's Table 3"
  /usr/bin/python3 "${repo}/scripts/reproduction.py" compare "${out}/paper_experiment" "${out}/experiment" \
    --out "${out}"
  echo "report: ${out}/reproduction.md, ${out}/reproduction.png"
  echo
  local colony_seeds=${LM_NAV_COLONY_SEEDS:-20}
  echo "== the foraging colony: 2 scouts and 1-32 foragers sharing routes, food 60-90 cells from the nest,"
  echo "   against no sharing and the oracle on the same ${colony_seeds} worlds, and over a lossy link"
  "$(bin lm_colony)" --seeds "${colony_seeds}" --loss 0,0.1,0.3,0.5 --vary "sources=1,6;band=30-50;source_amount=20" --quiet \
    --out "${out}/colony"
  "$(bin lm_world)" generate --spec "obstacles=yes,home=5:5,target_min_distance=60,target_max_distance=90,sources=3,source_amount=200" \
    --seed 1 --png "${out}/colony/world.png" > /dev/null
  /usr/bin/python3 "${repo}/scripts/plot_colony.py" "${out}/colony" > /dev/null
  echo "report: ${out}/colony/report.md, plots: ${out}/colony/colony_{food,size,ratio,loss}.png, the first world: ${out}/colony/world.png"
  echo "-- the same colony with scouts that keep searching and foragers on the shortest route:"
  "$(bin lm_colony)" --seeds "${colony_seeds}" --foragers 8 --arms shared,search,oracle --scouts-idle search \
    --policy shortest --quiet | sed -n 2p
}

# doc/reproduction.md from its runs: every reading of the paper with its measured effect.
run_reproduction() {
  /usr/bin/python3 "${repo}/scripts/reproduction.py" doc "${ws}/devel/lib/lm_nav" --out "${repo}/doc/reproduction.md"
}

# Style gates: catkin_lint (warnings are errors) and clang-format against the root .clang-format.
lint() {
  local ok=0
  if ! (cd "${repo}" && catkin_lint --strict -q . > "${ws}/lint.log" 2>&1); then
    cat "${ws}/lint.log"; echo "lm_nav: catkin_lint found problems"; ok=1
  fi
  local files
  files=$(cd "${repo}" && git ls-files -co --exclude-standard '*.cpp' '*.h' 2>/dev/null || find include src test -name '*.cpp' -o -name '*.h')
  if command -v clang-format > /dev/null; then
    if ! (cd "${repo}" && echo "${files}" | xargs -r clang-format --dry-run --Werror > "${ws}/format.log" 2>&1); then
      head -20 "${ws}/format.log"; echo "lm_nav: clang-format would change the sources"; ok=1
    fi
  fi
  [ ${ok} -eq 0 ] && echo "lm_nav: catkin_lint and clang-format clean"
  return ${ok}
}

# The core, lab, vision and tool tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer in a
# workspace of their own (${ws}/asan); any report fails the suite.
run_sanitized_tests() {
  local asan="${ws}/asan"
  # -O1, the sanitizers' usual level: it compiles in far less time than -O3 and still finds what
  # they find (the build is most of this step). A build type of its own adds no other flags.
  local gtests="lm_nav_core_test lm_nav_lab_test lm_nav_vision_test lm_nav_tools_test"
  local flags="-O1 -DNDEBUG -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  link_package "${asan}"
  if ! (cd "${asan}" && catkin_make -j"${jobs}" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Sanitize \
      -DCMAKE_CXX_FLAGS="${flags}" -DCMAKE_EXE_LINKER_FLAGS="${flags}" -DCMAKE_SHARED_LINKER_FLAGS="${flags}" \
      ${gtests} > "${asan}/build.log" 2>&1); then
    tail -30 "${asan}/build.log"; echo "lm_nav: the sanitizer build failed (log: ${asan}/build.log)"; return 1
  fi
  # Two shards of each binary at once: many of the tests wait on the tools they run, one at a time.
  local rc=0 pids=() i test
  : > "${asan}/test.log"
  for test in ${gtests}; do
    pids=()
    for i in 0 1; do
      (cd "${asan}" && GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=${i} ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 \
        UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "${asan}/devel/lib/lm_nav/${test}" > "${asan}/test.${i}.log" 2>&1) &
      pids+=($!)
    done
    for i in "${pids[@]}"; do wait "${i}" || rc=$?; done
    cat "${asan}/test.0.log" "${asan}/test.1.log" >> "${asan}/test.log"
  done
  grep -E '^\[==========\] [0-9]+ tests? from .* ran|^\[  FAILED  \]' "${asan}/test.log" | sed 's/^/sanitized: /' || true
  if [ ${rc} -ne 0 ] || grep -qE 'runtime error:|ERROR: (Address|Leak)Sanitizer' "${asan}/test.log"; then
    grep -E -A8 'runtime error:|ERROR: (Address|Leak)Sanitizer' "${asan}/test.log" | head -40
    echo "lm_nav: the sanitized tests failed (log: ${asan}/test.log)"; return 1
  fi
  echo "lm_nav: sanitized core, lab, vision and tool tests clean (AddressSanitizer, UndefinedBehaviorSanitizer)"
}

run_tests() {
  local results="${ws}/build/test_results"
  rm -rf "${results}"
  # The sanitized build and tests, then the fuzz runs, go on meanwhile in the background: the
  # rostests below spend most of their time waiting on ROS, not on the cores.
  local background_log="${ws}/background.log"
  ( status=0; run_sanitized_tests || status=1
    # A few seconds of fuzzing each parser on its corpus: any crash fails the suite.
    bash "${repo}/scripts/fuzz.sh" --seconds 3 || status=1
    exit ${status} ) > "${background_log}" 2>&1 &
  local background_pid=$!
  local build_ok=0
  (cd "${ws}" && catkin_make -j"${jobs}" run_tests > "${ws}/test.log" 2>&1) || build_ok=$?
  # Failing test cases, then each executable's totals.
  grep -E '^\[  FAILED  \]|^\[==========\] [0-9]+ tests? from .* ran' "${ws}/test.log" || true
  local status=0
  if grep -q '^Invoking "make .*run_tests" failed' "${ws}/test.log" && ! grep -q '^\[==========\]' "${ws}/test.log"; then
    tail -40 "${ws}/test.log"
    echo "lm_nav: building the tests failed (log: ${ws}/test.log)"
    status=1
  fi
  catkin_test_results "${results}" > "${ws}/test_results.txt" 2>&1 || status=1
  grep -E "^[^ ].*(failure|error)" "${ws}/test_results.txt" | grep -v "0 errors, 0 failures" || true
  lint || status=1
  # The install space on its own: no source paths in binaries, tools and a launch from elsewhere.
  bash "${repo}/scripts/install_test.sh" || status=1
  # rviz on a virtual screen against a running experiment and a colony: the screenshot must show the world.
  (set +u && source "${ws}/devel/setup.bash" && bash "${repo}/scripts/rviz_test.sh") || status=1
  (set +u && source "${ws}/devel/setup.bash" && bash "${repo}/scripts/rviz_test.sh" --colony) || status=1
  local background_ok=0
  wait ${background_pid} || background_ok=$?
  cat "${background_log}"
  [ ${background_ok} -eq 0 ] || status=1
  # The tools on the list of hostile inputs: any crash, hang or wrong status fails the suite.
  bash "${repo}/scripts/hostile_inputs.sh" "${ws}/devel/lib/lm_nav" || status=1
  # One plain closing line, counted from the JUnit files.
  /usr/bin/python3 "${repo}/scripts/test_summary.py" "${results}" || status=1
  return ${status}
}

cmd=${1:-main}
case "${cmd}" in
  main) install_deps "${packages[@]}"; build; run_main ;;
  test)
    install_deps "${packages[@]}" "${fuzz_packages[@]}"; build; status=0
    run_tests || status=1; check_warnings || status=1; exit ${status} ;;
  build) install_deps "${packages[@]}"; build ;;
  reproduction) install_deps "${packages[@]}"; build; run_reproduction ;;
  fuzz) install_deps "${fuzz_packages[@]}"; bash "${repo}/scripts/fuzz.sh" "${@:2}" ;;
  *) echo "usage: $0 main|test|build|fuzz|reproduction" >&2; exit 2 ;;
esac
