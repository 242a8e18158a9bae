#!/usr/bin/env bash
# Fuzzes the parsers with libFuzzer, outside catkin:
#   scripts/fuzz.sh [--runs N] [--seconds S] [--target NAME]
# Targets (fuzz/<NAME>_fuzzer.cpp, seed corpus fuzz/corpus/<NAME>):
#   route_codec   the compact route decoder
#   route_csv     the route CSV reader (raw triples, packed records)
#   world_yaml    the world YAML loader
#   palette       the camera palette file reader
#   param_text    the parameter text parser (trial and generator specs, checked integers)
#   conversions   the ROS message conversions (needs the catkin workspace's generated headers)
# Each is built with clang (-fsanitize=fuzzer,address,undefined) and run on its seed corpus for N
# executions (default 1000000) or S seconds; the executions and the crashes of each are printed.
# Exit status 1 on a crash (the input is kept under <workspace>/fuzz/artifacts/<NAME>); 2 when
# clang or its fuzzer runtime is missing (scripts/run.sh fuzz installs them).
set -euo pipefail

export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${LM_NAV_WS:-${repo}/.ws}
out="${ws}/fuzz"
cxx=${LM_NAV_FUZZ_CXX:-clang++}
runs=1000000
seconds=0
only=""
all_targets=(route_codec route_csv world_yaml palette param_text conversions)
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --target) only=$2; shift 2 ;;
    *) echo "usage: $0 [--runs N] [--seconds S] [--target NAME]" >&2; exit 2 ;;
  esac
done
if ! command -v "${cxx}" > /dev/null; then
  echo "lm_nav fuzz: ${cxx} not found (scripts/run.sh fuzz installs clang and libclang-rt-14-dev)" >&2
  exit 2
fi
targets=("${all_targets[@]}")
[ -n "${only}" ] && targets=("${only}")

flags=(-std=c++17 -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined -Wall -Wextra -Wpedantic -Werror
  -I"${repo}/include" -isystem /usr/include/opencv4)
mkdir -p "${out}/obj"

# The library sources once, as objects instrumented for the fuzzer; each rebuilt only when it or a
# header changed.
lib_srcs=("${repo}"/src/lm_core/*.cpp "${repo}"/src/lm_lab/route_io.cpp "${repo}"/src/lm_lab/world_io.cpp
  "${repo}"/src/lm_lab/generator.cpp "${repo}"/src/lm_lab/coverage.cpp "${repo}"/src/lm_lab/output_files.cpp
  "${repo}"/src/lm_lab/palette_io.cpp "${repo}"/src/lm_lab/yaml_text.cpp
  "${repo}"/src/lm_vision/palette.cpp)
newest_header=$(find "${repo}/include" -name '*.h' -printf '%T@\n' | sort -n | tail -1)
objs=()
for src in "${lib_srcs[@]}"; do
  obj="${out}/obj/$(basename "$(dirname "${src}")")_$(basename "${src}" .cpp).o"
  objs+=("${obj}")
  if [ ! -f "${obj}" ] || [ "${src}" -nt "${obj}" ] || \
     [ "$(stat -c %Y "${obj}")" -lt "${newest_header%.*}" ]; then
    "${cxx}" "${flags[@]}" -fsanitize=fuzzer-no-link -c "${src}" -o "${obj}"
  fi
done

build_target() {
  local name=$1 exe="${out}/$1_fuzzer" extra_srcs=() extra_flags=() libs=(-lyaml-cpp -lopencv_core -lopencv_imgcodecs)
  if [ "${name}" = conversions ]; then
    if [ ! -f "${ws}/devel/include/lm_nav/PackedRoute.h" ]; then
      echo "lm_nav fuzz: conversions needs the built workspace (${ws}/devel/include); run scripts/run.sh build" >&2
      return 2
    fi
    extra_srcs=("${repo}/src/lm_ros/conversions.cpp" "${repo}/src/lm_ros/compact_route.cpp")
    extra_flags=(-I"${ws}/devel/include")
    libs+=(-lroscpp -lrosconsole -lroscpp_serialization -lrostime -lcpp_common -lxmlrpcpp -lboost_system)
  fi
  if [ ! -x "${exe}" ] || [ -n "$(find "${repo}/fuzz/${name}_fuzzer.cpp" "${extra_srcs[@]}" "${objs[@]}" \
      -newer "${exe}" 2>/dev/null)" ]; then
    "${cxx}" "${flags[@]}" "${extra_flags[@]}" -fsanitize=fuzzer "${repo}/fuzz/${name}_fuzzer.cpp" \
      "${extra_srcs[@]}" "${objs[@]}" "${libs[@]}" -o "${exe}"
  fi
}

limit=(-runs="${runs}")
[ "${seconds}" -gt 0 ] && limit=(-max_total_time="${seconds}")
status=0
for name in "${targets[@]}"; do
  if [ ! -f "${repo}/fuzz/${name}_fuzzer.cpp" ]; then
    echo "lm_nav fuzz: unknown target '${name}' (expected one of ${all_targets[*]})" >&2
    exit 2
  fi
  build_target "${name}" || { status=1; continue; }
  art="${out}/artifacts/${name}"
  mkdir -p "${art}"
  rm -rf "${out}/corpus/${name}"
  mkdir -p "${out}/corpus/${name}"
  rm -f "${art}"/crash-* "${art}"/leak-* "${art}"/timeout-* "${art}"/oom-*
  rc=0
  # The first corpus folder takes the new inputs, so the repository's seed corpus stays as it is.
  "${out}/${name}_fuzzer" "${limit[@]}" -timeout=10 -rss_limit_mb=1024 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="${art}/" "${out}/corpus/${name}" "${repo}/fuzz/corpus/${name}" \
    > "${out}/${name}.log" 2>&1 || rc=$?
  executions=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "${out}/${name}.log" | grep -oE '[0-9]+$' || echo 0)
  crashes=$(find "${art}" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
    -o -name 'oom-*' \) | wc -l)
  echo "lm_nav fuzz: ${name}: executions: ${executions}, crashes: ${crashes}"
  if [ "${rc}" -ne 0 ] || [ "${crashes}" -ne 0 ]; then
    grep -E 'ERROR|SUMMARY|==[0-9]+==' "${out}/${name}.log" | head -20 || tail -20 "${out}/${name}.log"
    ls "${art}"
    echo "lm_nav fuzz: ${name} failed (log: ${out}/${name}.log)"
    status=1
  fi
done
exit ${status}
