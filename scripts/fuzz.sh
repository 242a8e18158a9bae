#!/usr/bin/env bash
# Fuzzes the compact route decoder with libFuzzer, outside catkin:
#   scripts/fuzz.sh [--runs N] [--seconds S]
# builds fuzz/route_codec_fuzzer.cpp with clang (-fsanitize=fuzzer,address,undefined), runs it on
# the seed corpus fuzz/corpus/route_codec for N executions (default 1000000) or S seconds, and
# prints the executions and the crashes. Exit status 1 on a crash (the input is kept under
# <workspace>/fuzz/artifacts); 2 when clang or its fuzzer runtime is missing (scripts/run.sh fuzz
# installs them).
set -euo pipefail

export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${LM_NAV_WS:-${repo}/.ws}
out="${ws}/fuzz"
cxx=${LM_NAV_FUZZ_CXX:-clang++}
runs=1000000
seconds=0
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    *) echo "usage: $0 [--runs N] [--seconds S]" >&2; exit 2 ;;
  esac
done
if ! command -v "${cxx}" > /dev/null; then
  echo "lm_nav fuzz: ${cxx} not found (scripts/run.sh fuzz installs clang and libclang-rt-14-dev)" >&2
  exit 2
fi

mkdir -p "${out}/artifacts"
rm -rf "${out}/corpus"
mkdir -p "${out}/corpus"
exe="${out}/route_codec_fuzzer"
srcs=(src/lm_core/route_codec.cpp src/lm_core/route.cpp src/lm_core/direction.cpp)
# Rebuilt only when a source changed.
if [ ! -x "${exe}" ] || [ -n "$(cd "${repo}" && find fuzz/route_codec_fuzzer.cpp "${srcs[@]}" include/lm_nav/core \
    -newer "${exe}" 2>/dev/null)" ]; then
  (cd "${repo}" && "${cxx}" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -Wall -Wextra -Wpedantic -Werror -Iinclude fuzz/route_codec_fuzzer.cpp "${srcs[@]}" -o "${exe}")
fi

limit=(-runs="${runs}")
[ "${seconds}" -gt 0 ] && limit=(-max_total_time="${seconds}")
rm -f "${out}"/artifacts/crash-* "${out}"/artifacts/leak-* "${out}"/artifacts/timeout-* "${out}"/artifacts/oom-*
rc=0
# The first corpus folder takes the new inputs, so the repository's seed corpus stays as it is.
"${exe}" "${limit[@]}" -timeout=10 -rss_limit_mb=1024 -max_len=4096 -print_final_stats=1 \
  -artifact_prefix="${out}/artifacts/" "${out}/corpus" "${repo}/fuzz/corpus/route_codec" \
  > "${out}/fuzz.log" 2>&1 || rc=$?
executions=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "${out}/fuzz.log" | grep -oE '[0-9]+$' || echo 0)
crashes=$(find "${out}/artifacts" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
  -o -name 'oom-*' \) | wc -l)
echo "lm_nav fuzz: route_codec: executions: ${executions}, crashes: ${crashes}"
if [ "${rc}" -ne 0 ] || [ "${crashes}" -ne 0 ]; then
  grep -E 'ERROR|SUMMARY|==[0-9]+==' "${out}/fuzz.log" | head -20 || tail -20 "${out}/fuzz.log"
  ls "${out}/artifacts"
  echo "lm_nav fuzz: the decoder failed (log: ${out}/fuzz.log)"
  exit 1
fi
