#!/usr/bin/env bash
# Runs the command-line tools on a list of bad and edge inputs, as a hostile user would, and
# counts the outcomes:
#   scripts/hostile_inputs.sh [BIN_DIR]      (default: the workspace's devel/lib/lm_nav)
# Each case names the exit status it must end with. A case is
#   clean   the expected status; on status 2 a message on standard error and nothing on standard
#           output; its extra check (files left behind or kept) holds
#   crash   killed by a signal, or an abort or sanitizer report on standard error
#   hang    still running after HOSTILE_TIMEOUT seconds (default 20)
#   wrong   anything else (wrong status, output after an error, a file left or replaced)
# Every case runs in a temporary folder under an address-space limit of HOSTILE_MEMORY_KB (default
# 4 GB), so a runaway allocation ends as an abort rather than swapping. Exit status 1 unless every
# case is clean (HOSTILE_VERBOSE=1 prints each case).
set -uo pipefail

export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-${LM_NAV_WS:-${repo}/.ws}/devel/lib/lm_nav}
timeout_s=${HOSTILE_TIMEOUT:-20}
memory_kb=${HOSTILE_MEMORY_KB:-4000000}
T=$(mktemp -d "${TMPDIR:-/tmp}/lm_nav_hostile_XXXXXX")
trap 'rm -rf "${T}"' EXIT
W="${bin}/lm_world" R="${bin}/lm_route" TR="${bin}/lm_trial" E="${bin}/lm_experiment"
B="${bin}/lm_benchmark" S="${bin}/lm_wire_survey" CS="${bin}/lm_camera_survey" C="${bin}/lm_colony"
DEF="${repo}/config/worlds/default.yaml"
# A small colony study, fast enough to run many times.
CK="--seeds 2 --ticks 300 --foragers 1 --headline 1 --arms shared,oracle --quiet"
CK+=" --world home=5:5,target_min_distance=10,target_max_distance=20,sources=1,source_amount=5"
export W R TR E B S CS C T DEF CK

tried=0 clean=0 crash=0 hang=0 wrong=0
failed_names=()

# world NAME SIZE OBSTACLES [EXTRA]: a small world file T/NAME.yaml.
world() {
  local name=$1 size=$2 obstacles=$3 extra=${4:-}
  cat > "${T}/${name}.yaml" << EOF
width: ${size%,*}
height: ${size#*,}
topology: bounded
home: {cell: [2, 2], heading: 0, nest_colour: hive}
target: {colour: food, cell: [15, 15]}
landmarks:
  - {colour: red, cell: [5, 5]}
  - {colour: blue, cell: [15, 5]}
  - {colour: green, cell: [5, 15]}
obstacles: ${obstacles}
${extra}
EOF
}

# literal TEXT: TEXT as an extended regular expression that matches it alone.
literal() {
  printf '%s' "$1" | sed 's/[][\.*^$(){}+?|/]/\\&/g'
}

# check NAME EXPECTED CHECK COMMAND [PATTERN]: runs COMMAND (bash) in a fresh folder T/work;
# EXPECTED is a status or statuses like 0|1; CHECK is a bash condition run afterwards in the same
# folder; PATTERN, an extended regular expression standard error must match (its message; by
# default, for status 2, that the message names the tool, the input file or its line).
check() {
  local name=$1 expected=$2 extra=$3 cmd=$4 pattern=${5:-}
  # Without a pattern of its own, a refusal still says who refuses: the tool, or the input's line.
  [ -z "${pattern}" ] && [ "${expected}" = 2 ] && pattern='^(lm_[a-z_]+: |line [0-9]+: |[^ :]+: )'

  rm -rf "${T}/work" && mkdir -p "${T}/work"
  local rc=0
  # The outer braces keep the shell's own "Killed" / "Aborted" notices off the report.
  { (cd "${T}/work" && ulimit -v "${memory_kb}" && timeout -s KILL "${timeout_s}" bash -c "${cmd}" \
    > "${T}/out" 2> "${T}/err") || rc=$?; } 2> /dev/null
  local verdict=clean
  if [ ${rc} -eq 137 ] && [ ! -s "${T}/err" ]; then
    verdict=hang
  elif [ ${rc} -ge 128 ] || grep -qE 'terminate called|Aborted|AddressSanitizer|runtime error:|Segmentation' "${T}/err"; then
    verdict=crash
  elif ! [[ "|${expected}|" == *"|${rc}|"* ]]; then
    verdict=wrong
  elif [ ${rc} -eq 2 ] && { [ -s "${T}/out" ] || [ ! -s "${T}/err" ]; }; then
    verdict=wrong
  elif [ -n "${extra}" ] && ! (cd "${T}/work" && eval "${extra}"); then
    verdict=wrong
  elif [ -n "${pattern}" ] && ! grep -qE -e "${pattern}" "${T}/err"; then
    verdict=wrong
  fi
  tried=$((tried + 1))
  case ${verdict} in
    clean) clean=$((clean + 1)) ;;
    crash) crash=$((crash + 1)) ;;
    hang) hang=$((hang + 1)) ;;
    wrong) wrong=$((wrong + 1)) ;;
  esac
  if [ "${verdict}" != clean ]; then
    failed_names+=("${verdict}: ${name} (status ${rc}, expected ${expected}${pattern:+, /${pattern}/}): $(head -c 160 "${T}/err" | tr '\n' ' ')")
  fi
  [ -n "${HOSTILE_VERBOSE:-}" ] && echo "${verdict} ${name} (status ${rc})"
}

# --- worlds ---------------------------------------------------------------------------------------
world ok 20,20 "[]"
world huge_block 20,20 "[[19, 19, 2147483647, 2147483647]]"
world wide_block 20,20 "[[0, 0, 21, 1]]"
world huge_grid 100000,100000 "[]"
world big_grid 20000,20000 "[]"
world wrapped_cell 20,20 "[]"
sed -i 's/cell: \[5, 5\]/cell: [4294967301, 5]/' "${T}/wrapped_cell.yaml"
world wrapped_width 20,20 "[]"
sed -i 's/^width: 20/width: 4294967316/' "${T}/wrapped_width.yaml"
world wrapped_block 20,20 "[[4294967298, 8, 1, 1]]"
world duplicate_key 20,20 "[]" "width: 30"
world duplicate_home_key 20,20 "[]"
sed -i 's/heading: 0,/heading: 0, heading: 90,/' "${T}/duplicate_home_key.yaml"
world centre_covered 20,20 "[[8, 8, 5, 5]]"
world many_blocks 20,20 "[$(for i in $(seq 1 3000); do printf '[0, 19, 1, 1], '; done)[0, 19, 1, 1]]"
world heading_inf 20,20 "[]"
sed -i 's/heading: 0,/heading: .inf,/' "${T}/heading_inf.yaml"
world display_wrap 20,20 "[]"
sed -i 's/cell: \[5, 5\]}/cell: [5, 5], display: [4294967296, 0, 0]}/' "${T}/display_wrap.yaml"

check "world show: a valid world" "0|1" "" '"$W" show "$T/ok.yaml"'
check "world show: a block of 2^31 cells" 2 "" '"$W" show "$T/huge_block.yaml"'
check "world show: a block wider than the grid" 2 "" '"$W" show "$T/wide_block.yaml"'
check "world show: 100000 x 100000" 2 "" '"$W" show "$T/huge_grid.yaml"'
check "world show: 20000 x 20000" 2 "" '"$W" show "$T/big_grid.yaml"'
check "world show: a cell above 2^32" 2 "" '"$W" show "$T/wrapped_cell.yaml"'
check "world show: a width above 2^32" 2 "" '"$W" show "$T/wrapped_width.yaml"'
check "world show: a block corner above 2^32" 2 "" '"$W" show "$T/wrapped_block.yaml"'
check "world show: a display value 2^32" 2 "" '"$W" show "$T/display_wrap.yaml"'
check "world show: a duplicate top-level key" 2 "" '"$W" show "$T/duplicate_key.yaml"'
check "world show: a duplicate key in home" 2 "" '"$W" show "$T/duplicate_home_key.yaml"'
check "world show: obstacles on the grid centre, home elsewhere" "0|1" "" '"$W" show "$T/centre_covered.yaml"'
check "world show: 3001 blocks" "0|1" "" '"$W" show "$T/many_blocks.yaml"'
check "world show: heading .inf" 2 "" '"$W" show "$T/heading_inf.yaml"'
check "world show: a missing file" 2 "" '"$W" show "$T/none.yaml"'
check "world show: a folder" 2 "" '"$W" show "$T"'
check "world show: --view-range 0" 2 "" '"$W" show "$DEF" --view-range 0'
check "world show: --view-range -5" 2 "" '"$W" show "$DEF" --view-range -5'
check "world show: --view-range nan" 2 "" '"$W" show "$DEF" --view-range nan'
check "world show: --view-range 1e9" 2 "" '"$W" show "$DEF" --view-range 1e9'
check "world show: stdout on a full disk" 2 "" '"$W" show "$DEF" > /dev/full'
check "world show: --png in a missing folder" 2 "" '"$W" show "$DEF" --png nodir/w.png'
check "world generate: --seed 2^64" 2 "" '"$W" generate --seed 18446744073709551616'
check "world generate: --seed -1" 2 "" '"$W" generate --seed -1'
check "world generate: width 2^32 + 20" 2 "" '"$W" generate --spec width=4294967316'
check "world generate: width 100000 x 100000" 2 "" '"$W" generate --spec width=100000,height=100000'
check "world generate: block_max 1000000" 2 "" '"$W" generate --spec block_min=1000000,block_max=1000000'
check "world generate: irregular_count 10^9" 2 "" '"$W" generate --spec landmarks=irregular,irregular_count=1000000000'
check "world generate: spacing 2^32 + 2" 2 "" '"$W" generate --spec spacing=4294967298'
check "world generate: width 0" 2 "" '"$W" generate --spec width=0'
check "world generate: stdout on a full disk" 2 "" '"$W" generate > /dev/full'
check "world generate: --out through a symlink" 0 '[ -L link.yaml ] && grep -q width real.yaml' \
  'touch real.yaml && ln -s real.yaml link.yaml && "$W" generate --out link.yaml'
check "world generate: --out onto a folder" 2 '[ -d adir ] && [ -z "$(ls -A)" -o "$(ls -A)" = adir ]' \
  'mkdir adir && "$W" generate --out adir'
check "world generate: --out in a missing folder" 2 '[ -z "$(ls -A)" ]' '"$W" generate --out nodir/w.yaml'
check "world generate: --out kept when --png fails" 2 '[ -z "$(ls -A)" ]' \
  '"$W" generate --out w.yaml --png nodir/w.png'

# --- routes ---------------------------------------------------------------------------------------
printf '1,R,red\n2,R,red\n3,F,blue\n' > "${T}/raw.csv"
printf '1,R,red\n2,X,red\n' > "${T}/bad_dir.csv"
printf '4294967297,R,red\n' > "${T}/wrapped_step.csv"
printf '99999999999999999999,R,red\n' > "${T}/huge_step.csv"
printf '1,R,red,extra\n' > "${T}/extra_field.csv"
printf '1,R,red\n0,R,red\n' > "${T}/backwards.csv"
"${R}" pack "${T}/raw.csv" > "${T}/packed.csv" 2> /dev/null
check "route pack: a valid file" 0 "" '"$R" pack "$T/raw.csv"'
check "route pack: under a 200 MB address-space limit" 0 "" '(ulimit -v 200000; "$R" pack "$T/raw.csv")'
check "route pack: an unknown direction" 2 "" '"$R" pack "$T/bad_dir.csv"'
check "route pack: a step above 2^32" 2 "" '"$R" pack "$T/wrapped_step.csv"'
check "route pack: a step of 20 digits" 2 "" '"$R" pack "$T/huge_step.csv"'
check "route pack: four fields" 2 "" '"$R" pack "$T/extra_field.csv"'
check "route pack: steps going back" 2 "" '"$R" pack "$T/backwards.csv"'
check "route pack: a missing file" 2 "" '"$R" pack "$T/none.csv"'
check "route pack: a folder" 2 "" '"$R" pack "$T"'
check "route pack: stdout on a full disk" 2 "" '"$R" pack "$T/raw.csv" > /dev/full'
check "route plan: stdout on a full disk" 2 "" '"$R" plan "$T/packed.csv" > /dev/full'
check "route stats: stdout on a full disk" 2 "" '"$R" stats "$T/raw.csv" > /dev/full'
check "route stats --wire: stdout on a full disk" 2 "" '"$R" stats --wire "$T/raw.csv" > /dev/full'
check "route encode: stdout on a full disk" 2 "" '"$R" encode "$T/packed.csv" > /dev/full'
check "route encode: --target without a value" 2 "" '"$R" encode --target < "$T/packed.csv" > x.lrt'
check "route decode: not a route" 2 "" '"$R" decode "$T/raw.csv"'
check "route: an unknown subcommand" 2 "" '"$R" frobnicate'
check "route: --help" 0 "" '"$R" --help'

# --- trials ---------------------------------------------------------------------------------------
check "trial: a valid world" "0|1" "" '"$TR" --world "$DEF" --seed 1'
check "trial: --seed 2^64" 2 "" '"$TR" --world "$DEF" --seed 18446744073709551616'
check "trial: --params max_ticks 2^32 + 1" 2 "" '"$TR" --world "$DEF" --params max_ticks=4294967297'
check "trial: --params view_range 0" 2 "" '"$TR" --world "$DEF" --params view_range=0'
check "trial: --generate width 2^32 + 20" 2 "" '"$TR" --generate width=4294967316'
check "trial: --generate 100000 x 100000" 2 "" '"$TR" --generate width=100000,height=100000'
check "trial: a block of 2^31 cells" 2 "" '"$TR" --world "$T/huge_block.yaml"'
check "trial: stdout on a full disk" 2 "" '"$TR" --world "$DEF" > /dev/full'
check "trial: --csv on a full disk" 2 "" '"$TR" --world "$DEF" --csv /dev/full'
check "trial: --trace on a full disk" 2 "" '"$TR" --world "$DEF" --trace /dev/full'
check "trial: --csv in a missing folder" 2 '[ -z "$(ls -A)" ]' '"$TR" --world "$DEF" --csv nodir/t.csv'
check "trial: --trace in a missing folder, --csv given" 2 '[ -z "$(ls -A)" ]' \
  '"$TR" --world "$DEF" --csv t.csv --trace nodir/t.csv'
check "trial: --png in a missing folder, --csv given" 2 '[ -z "$(ls -A)" ]' \
  '"$TR" --world "$DEF" --csv t.csv --png nodir/t.png'
check "trial: --csv through a symlink" "0|1" '[ -L link.csv ] && grep -q seed real.csv' \
  'touch real.csv && ln -s real.csv link.csv && "$TR" --world "$DEF" --csv link.csv'
check "trial: --csv onto a folder" 2 '[ -d adir ]' 'mkdir adir && "$TR" --world "$DEF" --csv adir'
check "trial: --preset a missing file" 2 "" '"$TR" --world "$DEF" --preset "$T/none.yaml"'

# --- experiments ----------------------------------------------------------------------------------
K="--kinds obstacles=no,landmarks=regular --quiet"
export K
check "experiment: a small valid batch" 0 "" '"$E" --trials 2 $K'
check "experiment: --jobs 100000" 2 "" '"$E" --trials 1 --jobs 100000 $K'
check "experiment: --jobs 2^32 + 1" 2 "" '"$E" --trials 1 --jobs 4294967297 $K'
check "experiment: --trials 10^7" 2 "" '"$E" --trials 10000000 $K'
check "experiment: --trials 2^32 + 1" 2 "" '"$E" --trials 4294967297 $K'
check "experiment: --trials 0" 2 "" '"$E" --trials 0 $K'
check "experiment: --sweep-trials 10^7" 2 "" '"$E" --trials 1 --sweep view_range=10 --sweep-trials 10000000 $K'
check "experiment: --seed 2^64" 2 "" '"$E" --trials 1 --seed 18446744073709551616 $K'
check "experiment: --world-params block_max 10^6" 2 "" \
  '"$E" --trials 1 --world-params block_min=1000000,block_max=1000000 $K'
check "experiment: stdout on a full disk" 2 "" '"$E" --trials 1 $K > /dev/full'
check "experiment: --out is a file" 2 '[ "$(cat afile)" = old ]' 'echo old > afile && "$E" --trials 1 $K --out afile'
check "experiment: --out in a missing folder" 2 '[ -z "$(ls -A)" ]' '"$E" --trials 1 $K --out nodir/x'
check "experiment: --out writes its files" 0 '[ -s o/report.txt ] && [ -s o/trials.csv ] && [ -z "$(ls o | grep tmp)" ]' \
  '"$E" --trials 2 $K --out o'
check "experiment: --trials 1e3 (a float for an integer)" 2 "" '"$E" --trials 1e3 $K'
check "experiment: --trials 0x10 (hexadecimal)" 2 "" '"$E" --trials 0x10 $K'
check "experiment: --trials given twice" 2 "" '"$E" --trials 1 --trials 2 $K'
check "experiment: --shard 4/3" 2 '[ -z "$(ls -A)" ]' '"$E" --trials 3 $K --shard 4/3 --out p'
check "experiment: --shard without --out" 2 "" '"$E" --trials 3 $K --shard 1/3'
check "experiment: --shard writes only its part" 0 '[ "$(ls p)" = "$(printf "rows.csv\nshard.txt")" ]' \
  '"$E" --trials 3 $K --shard 2/3 --out p'
check "experiment merge: a folder that is no shard" 2 '[ "$(ls -A)" = adir ]' 'mkdir adir && "$E" merge adir --out m'
check "experiment merge: parts of different batches" 2 '[ ! -e m ]' \
  '"$E" --trials 3 $K --shard 1/2 --out a > /dev/null && "$E" --trials 4 $K --shard 2/2 --out b > /dev/null &&
   "$E" merge a b --out m'
check "experiment merge: a part missing" 2 '[ ! -e m ]' '"$E" --trials 3 $K --shard 1/2 --out a > /dev/null && "$E" merge a --out m'
check "experiment: a kind with no routes reports no success" 0 '! grep -q "100.0 +- 0.0" ../out' \
  '"$E" --trials 2 $K --params max_ticks=1'

# --- a set of outputs is all or nothing (issue 27, class 1) -----------------------------------------
# An immutable file (chattr +i) cannot be replaced even by root; "old" files must stay as they were.
if chattr +i "${T}/ok.yaml" 2> /dev/null; then
  chattr -i "${T}/ok.yaml"
  immutable() { echo "$2" > "$1" && chattr +i "$1"; }
  export -f immutable
  kept='[ "$(cat a)" = olda ] && [ "$(cat b)" = oldb ] && chattr -i b && [ "$(ls -A)" = "$(printf "a\nb")" ]'
  check "trial: --trace unreplaceable keeps --csv" 2 "${kept}" \
    'echo olda > a && immutable b oldb && "$TR" --world "$DEF" --csv a --trace b'
  check "trial: --png unreplaceable keeps --csv" 2 "${kept}" \
    'echo olda > a && immutable b oldb && "$TR" --world "$DEF" --csv a --png b'
  check "world generate: --png unreplaceable keeps --out" 2 "${kept}" \
    'echo olda > a && immutable b oldb && "$W" generate --out a --png b'
  check "world show: --palette unreplaceable keeps --png" 2 "${kept}" \
    'echo olda > a && immutable b oldb && "$W" show "$DEF" --png a --palette b'
  check "experiment: report.txt unreplaceable keeps the folder" 2 \
    '[ "$(cat o/trials.csv)" = old ] && [ ! -e o/table3.csv ] && chattr -i o/report.txt && [ "$(ls -A o)" = "$(printf "report.txt\ntrials.csv")" ]' \
    'mkdir o && echo old > o/trials.csv && immutable o/report.txt old && "$E" --trials 1 $K --out o'
  check "colony: report.md unreplaceable keeps the folder" 2 \
    '[ "$(cat o/runs.csv)" = old ] && chattr -i o/report.md && [ "$(ls -A o)" = "$(printf "report.md\nruns.csv")" ]' \
    'mkdir o && echo old > o/runs.csv && immutable o/report.md old && "$C" $CK --out o'
  check "experiment merge: report.txt unreplaceable keeps the folder" 2 \
    '[ "$(cat m/trials.csv)" = old ] && chattr -i m/report.txt && [ "$(ls -A m)" = "$(printf "report.txt\ntrials.csv")" ]' \
    '"$E" --trials 2 $K --shard 1/1 --out p > /dev/null && mkdir m && echo old > m/trials.csv &&
     immutable m/report.txt old && "$E" merge p --out m'
  check "experiment: a shard's rows.csv unreplaceable keeps shard.txt" 2 \
    '[ "$(cat p/shard.txt)" = old ] && chattr -i p/rows.csv' \
    'mkdir p && echo old > p/shard.txt && immutable p/rows.csv old && "$E" --trials 2 $K --shard 1/2 --out p'
fi
check "trial: stdout on a full disk keeps --csv" 2 '[ "$(cat a)" = olda ] && [ "$(ls -A)" = a ]' \
  'echo olda > a && "$TR" --world "$DEF" --csv a > /dev/full'
check "world generate: stdout on a full disk keeps --out" 2 '[ "$(cat a)" = olda ] && [ "$(ls -A)" = a ]' \
  'echo olda > a && "$W" generate --out a > /dev/full'
check "experiment: stdout on a full disk makes no --out" 2 '[ -z "$(ls -A)" ]' '"$E" --trials 1 $K --out o > /dev/full'
check "trial: one file for --csv and --trace" 2 '[ "$(cat a)" = olda ]' 'echo olda > a && "$TR" --world "$DEF" --csv a --trace a'
check "trial: one file for --csv and --trace, once through a link" 2 '[ "$(cat a)" = olda ] && [ -L l ]' \
  'echo olda > a && ln -s a l && "$TR" --world "$DEF" --csv a --trace l'
check "trial: one file for --csv and --png, spelt ./a" 2 '[ "$(cat a)" = olda ]' \
  'echo olda > a && "$TR" --world "$DEF" --csv a --png ./a'
check "world generate: one file for --out and --png" 2 '[ ! -e a ]' '"$W" generate --out a --png a'
check "trial: a name of 255 bytes" "0|1" '[ -s "$(printf "n%.0s" $(seq 251)).csv" ] && [ "$(ls -A | wc -l)" = 1 ]' \
  '"$TR" --world "$DEF" --csv "$(printf "n%.0s" $(seq 251)).csv"'
check "experiment: a new report removes a stale sweep.csv" 0 '[ ! -e o/sweep.csv ] && [ ! -e o/sweep_slip.png ] && [ -s o/report.txt ]' \
  'mkdir o && echo stale > o/sweep.csv && echo stale > o/sweep_slip.png && "$E" --trials 1 $K --out o'
check "experiment: a sweep keeps its picture's name" 0 '[ -s o/sweep.csv ] && [ -e o/sweep_slip.png ]' \
  'mkdir o && echo old > o/sweep_slip.png && "$E" --trials 1 $K --sweep slip=0,0.1 --out o'

# --- signals leave nothing behind (class 5) -------------------------------------------------------
for sig in INT TERM HUP; do
  check "experiment: SIG${sig} during the run leaves no --out" 124 '[ -z "$(ls -A)" ]' \
    "timeout -s ${sig} 1 \"\$E\" --trials 50000 --quiet --out o"
  check "experiment: SIG${sig} during a shard leaves no part" 124 '[ -z "$(ls -A)" ]' \
    "timeout -s ${sig} 1 \"\$E\" --trials 50000 --quiet --shard 1/2 --out p"
  check "experiment: SIG${sig} keeps an old --out" 124 '[ "$(ls -A o)" = trials.csv ] && [ "$(cat o/trials.csv)" = old ]' \
    "mkdir o && echo old > o/trials.csv && timeout -s ${sig} 1 \"\$E\" --trials 50000 --quiet --out o"
done

check "experiment merge: a manifest of 10^6 lines" 2 "" \
  '"$E" --trials 2 $K --shard 1/1 --out p > /dev/null && yes "x: y" | head -n 1000000 >> p/shard.txt && "$E" merge p --out m' \
  "more than 1000 lines"
check "experiment merge: a rows.csv line of 100 MB" 2 '[ ! -e m ]' \
  '"$E" --trials 2 $K --shard 1/1 --out p > /dev/null && head -c 100000000 /dev/zero | tr "\0" 1 >> p/rows.csv &&
   (ulimit -v 1000000; "$E" merge p --out m)' "longer than 65536 bytes"

# --- the other tools ------------------------------------------------------------------------------
check "benchmark: --help" 0 "" '"$B" --help'
check "benchmark: an unknown option" 2 "" '"$B" --frobnicate'
check "wire survey: --trials 10^7" 2 "" '"$S" --trials 10000000'
check "wire survey: --trials 2^32 + 1" 2 "" '"$S" --trials 4294967297'
check "wire survey: --first-seed 2^64" 2 "" '"$S" --trials 1 --first-seed 18446744073709551616'
check "wire survey: stdout on a full disk" 2 "" '"$S" --trials 1 > /dev/full'

# --- the colony's study -----------------------------------------------------------------------------
check "colony: --seeds 10^6" 2 "" '"$C" --seeds 1000000' "^lm_colony: --seeds"
check "colony: 257 robots" 2 "" '"$C" --scouts 2 --foragers 255' "scouts \+ foragers"
check "colony: 65 list values" 2 "" '"$C" --foragers $(seq -s, 0 64)' "more than the limit of 64"
check "colony: --world sources=65" 2 "" '"$C" --world sources=65' "sources"
check "colony: --world source_amount=0" 2 "" '"$C" --world sources=1,source_amount=0' "source_amount"
check "colony: --seed 2^64 - 1 with 2 seeds" 2 "" '"$C" --seeds 2 --seed 18446744073709551615' "^lm_colony: "
check "colony: --out in a missing folder" 2 '[ ! -e no ]' '"$C" $CK --out no/such' "^lm_colony: "
check "colony: stdout on a full disk" 2 "" '"$C" $CK > /dev/full'
check "colony merge: a part missing" 2 '[ ! -e m ]' '"$C" $CK --shard 1/2 --out a > /dev/null && "$C" merge a --out m'
check "colony merge: parts of different studies" 2 '[ ! -e m ]' \
  '"$C" $CK --shard 1/2 --out a > /dev/null && "$C" $CK --ticks 200 --shard 2/2 --out b > /dev/null &&
   "$C" merge a b --out m'
check "colony merge: a runs.csv cut short" 2 '[ ! -e m ]' \
  '"$C" $CK --shard 1/1 --out p > /dev/null && head -c 200 p/runs.csv > p/x && mv p/x p/runs.csv &&
   "$C" merge p --out m' "runs.csv"
check "colony merge: a folder that is no shard" 2 '[ "$(ls -A)" = adir ]' 'mkdir adir && "$C" merge adir --out m'

# --- one number grammar (class 6) -----------------------------------------------------------------
# Integers: plain decimal; numbers: plain decimal with a point and an exponent. Each bad spelling
# against each numeric option of each tool, refused naming the option.
for v in '+5' '0x10' '1e3' ' 5' '5 ' '' '1.5' 'nan' '５' '--' '5k' '0b1'; do
  check "experiment: --trials '${v}'" 2 "" "\"\$E\" --trials '${v}' \$K" "^lm_experiment: --trials"
  check "experiment: --jobs '${v}'" 2 "" "\"\$E\" --trials 1 --jobs '${v}' \$K" "^lm_experiment: --jobs"
  check "experiment: --seed '${v}'" 2 "" "\"\$E\" --trials 1 --seed '${v}' \$K" "^lm_experiment: --seed"
  check "trial: --seed '${v}'" 2 "" "\"\$TR\" --world \"\$DEF\" --seed '${v}'" "^lm_trial: --seed"
  check "world generate: --seed '${v}'" 2 "" "\"\$W\" generate --seed '${v}'" "^lm_world: --seed"
  check "wire survey: --max-ticks '${v}'" 2 "" "\"\$S\" --trials 1 --max-ticks '${v}'" "^lm_wire_survey: --max-ticks"
  check "colony: --ticks '${v}'" 2 "" "\"\$C\" --ticks '${v}'" "^lm_colony: --ticks"
done
for v in '+5' '0x10' 'nan' 'inf' '-inf' '1e' '.' '-' '5.' '1e999' ' 5' '5,0'; do
  expect=2
  [ "${v}" = '5.' ] && expect="0|1"
  check "world show: --view-range '${v}'" "${expect}" "" "\"\$W\" show \"\$DEF\" --view-range '${v}'" \
    "$([ "${expect}" = 2 ] && echo '^lm_world: --view-range')"
done
for kv in 'view_range=0x10' 'slip=0x1' 'max_ticks=+5' 'slip=nan' 'view_range=inf' 'max_ticks=1e3' 'slip=.5e' \
  'max_ticks=010x' 'bearing_noise=+0' 'max_ticks=4294967296' 'slip=1,slip=0' 'max_ticks=10,max_ticks=20' \
  'novalue' '=5' 'no_such_key=1' 'view_range='; do
  check "trial: --params ${kv}" 2 "" "\"\$TR\" --world \"\$DEF\" --params '${kv}'" "^lm_trial: "
done
check "trial: --params max_ticks twice names it" 2 "" '"$TR" --world "$DEF" --params max_ticks=10,max_ticks=20' \
  "parameter 'max_ticks' given twice"
check "world generate: --spec width twice" 2 "" '"$W" generate --spec width=30,width=40' "parameter 'width' given twice"
check "world generate: --spec width=0x18" 2 "" '"$W" generate --spec width=0x18' "width"
check "world generate: --spec obstacle_density=+0.1" 2 "" '"$W" generate --spec obstacle_density=+0.1' "obstacle_density"
printf 'view_range: 0x10\n' > "${T}/preset_hex.yaml"
printf 'slip: 0.1\nslip: 0.2\n' > "${T}/preset_twice.yaml"
printf 'slip: 0.1\n---\nslip: 0.2\n' > "${T}/preset_two_docs.yaml"
printf -- '- slip\n- 0.1\n' > "${T}/preset_list.yaml"
printf 'slip: [0.1]\n' > "${T}/preset_nested.yaml"
printf 'slip: .inf\n' > "${T}/preset_inf.yaml"
printf 'slip: +0.1\n' > "${T}/preset_plus.yaml"
head -c 70000 /dev/zero | tr '\0' '#' > "${T}/preset_big.yaml"
printf 'slip: [\n' > "${T}/preset_syntax.yaml"
for f in hex twice two_docs list nested inf plus big syntax; do
  check "trial: --preset ${f}" 2 "" "\"\$TR\" --world \"\$DEF\" --preset \"\$T/preset_${f}.yaml\"" "preset_${f}.yaml: "
done
check "trial: --preset a folder" 2 "" '"$TR" --world "$DEF" --preset "$T/"' "is not a regular file|cannot open"
check "experiment: --preset with two documents" 2 "" '"$E" --trials 1 $K --preset "$T/preset_two_docs.yaml"' \
  "more than one YAML document"

# --- flags, keys and options with two meanings (class 6) -------------------------------------------
for cmd in '"$E" --trials 1 $K --quiet' '"$E" --trials 1 $K --deviations --deviations' \
  '"$E" --trials 1 $K --ablation --ablation' '"$R" plan --reverse --reverse "$T/packed.csv"' \
  '"$R" plan --paper-sides --paper-sides "$T/packed.csv"' '"$R" stats --wire --wire "$T/raw.csv"' \
  '"$S" --trials 1 --trials 1' '"$E" --trials 1 --seed 1 --seed 1 $K' '"$TR" --world "$DEF" --world "$DEF"' \
  '"$TR" --world "$DEF" --seed 1 --seed 2' '"$W" generate --seed 1 --seed 1' '"$W" generate --out a --out b' \
  '"$E" --trials 1 $K --out o --out p' '"$R" encode --target a --target b < "$T/packed.csv"' \
  '"$B" --world "$DEF" --world "$DEF"'; do
  check "given twice: ${cmd}" 2 '[ -z "$(ls -A)" ]' "${cmd}" "given more than once"
done
check "experiment: --sweep-trials without --sweep" 2 "" '"$E" --trials 1 --sweep-trials 3 $K' "requires --sweep"
check "experiment: --world with --world-params" 2 "" '"$E" --trials 1 --world "$DEF" --world-params block_max=3' \
  "excludes --world"
check "experiment: --world with --topology" 2 "" '"$E" --trials 1 --world "$DEF" --topology torus' "excludes --world"
check "experiment: a kind given twice" 2 "" '"$E" --trials 1 --quiet --kinds "obstacles=no,landmarks=regular;obstacles=no,landmarks=regular"' \
  "given twice"
check "experiment: a sweep key given twice" 2 "" '"$E" --trials 1 $K --sweep "slip=0,0.1;slip=0.2"' "sweep 'slip' given twice"
check "experiment: a sweep value given twice" 2 "" '"$E" --trials 1 $K --sweep slip=0.1,0.1' "value '0.1' given twice"
check "experiment: a follower given twice" 2 "" '"$E" --trials 1 $K --followers route,route' "listed twice"
check "route: two subcommands (pack plan FILE)" 2 "" '"$R" pack plan "$T/raw.csv"' "more than one input file"
check "route: plan with two files" 2 "" '"$R" plan "$T/packed.csv" "$T/packed.csv"' "more than one input file"
check "experiment merge: a batch option after merge" 2 "" '"$E" merge a --trials 3' "unknown option|merge takes"
check "experiment: seeds wrapping past 2^64-1" 2 "" '"$E" --seed 18446744073709551615 --trials 2 $K' "do not wrap"
check "experiment: the last seed 2^64-1" 0 "" '"$E" --seed 18446744073709551614 --trials 2 $K'
check "experiment: sweep trials wrapping past 2^64-1" 2 "" \
  '"$E" --seed 18446744073709551615 --trials 1 --sweep slip=0 --sweep-trials 2 $K' "do not wrap"
check "wire survey: seeds wrapping past 2^64-1" 2 "" '"$S" --first-seed 18446744073709551615 --trials 2' "do not wrap"
check "camera survey: seeds wrapping past 2^64-1" 2 "" \
  '"$CS" --seed 18446744073709551615 --trials 2 --quiet' "do not wrap"

# --- route steps and colours: one grammar for every reader (classes 3 and 6) -----------------------
i=0
for line in '+1,R,red' '-0,R,red' '-1,R,red' '0x1,R,red' '1e2,R,red' '1.0,R,red' ' 1,R,dark red' '1,R,a	b' \
  "1,R,$(printf '\xff')" "1,R,$(printf 'x%.0s' $(seq 300))" "1,R,é"; do
  i=$((i + 1))
  printf '%s\n' "${line}" > "${T}/triple_${i}.csv"
  check "route pack: line '${line:0:24}'" 2 "" "\"\$R\" pack \"\$T/triple_${i}.csv\"" "^line 1: "
  printf '1,F,%s\n' "${line#*,}" | sed 's/^1,F,R,/1,F,2,R,/' > "${T}/record_${i}.csv"
done
for i in 7 8 9 10 11; do
  printf '1,F,2,R,%s\n' "$(sed 's/^[^,]*,[^,]*,//' "${T}/triple_${i}.csv")" > "${T}/record_${i}.csv"
  check "route encode: a record's colour (case ${i})" 2 "" "\"\$R\" encode < \"\$T/record_${i}.csv\"" "^line 1: colour"
done

# --- world files: every invalid fixture through two tools (classes 2, 3, 6) ------------------------
for f in "${repo}"/test/fixtures/worlds/invalid/*.yaml; do
  expect=$(head -n 1 "${f}" | sed 's/^# expect: //')
  name=$(basename "${f}" .yaml)
  check "world show: fixture ${name}" 2 "" "\"\$W\" show '${f}'" "$(literal "${expect}")"
  check "trial: fixture ${name}" 2 "" "\"\$TR\" --world '${f}'" "$(literal "${expect}")"
done

# --- memory: a world file beyond the limits is refused before it is read or built (class 2) --------
# Each tool on a 50 MB file (refused unread), a 10 MB file of 10^6 blocks and one of 5 x 10^5
# landmarks (refused in one streaming pass): GNU time's peak resident set stays under the bound.
python3 - "${T}" << 'PY'
import sys
t = sys.argv[1]
head = ("width: 1000\nheight: 1000\ntopology: bounded\nhome: {cell: [2, 2], heading: 0}\n"
        "target: {colour: food, cell: [15, 15]}\n")
open(t + "/fifty_mb.yaml", "w").write(head + "obstacles: [" + "[0,9,1,1]," * 5000000 + "[0,9,1,1]]\n")
open(t + "/million_blocks.yaml", "w").write(head + "landmarks: [{colour: a, cell: [5, 5]}]\nobstacles: ["
                                            + "[0,9,1,1]," * 1000000 + "[0,9,1,1]]\n")
open(t + "/many_landmarks.yaml", "w").write(head + "landmarks:\n" + "  - {colour: a, cell: [5, 5]}\n" * 500000)
PY
bound_kb=${HOSTILE_WORLD_MEMORY_KB:-150000}
export bound_kb
for f in fifty_mb million_blocks many_landmarks; do
  for tool in '"$W" show' '"$TR" --world' '"$E" --trials 1 --quiet --world' '"$B" --world'; do
    check "memory: ${tool%% *} on ${f}" 2 '[ "$(tail -n 1 rss)" -lt "${bound_kb}" ]' \
      "/usr/bin/time -o rss -f %M ${tool} \"\$T/${f}.yaml\"" "limit"
  done
done

for f in "${failed_names[@]}"; do
  echo "  ${f}"
done
echo "hostile inputs: tried ${tried}, clean ${clean}, crash ${crash}, hang ${hang}, wrong ${wrong}"
[ ${clean} -eq ${tried} ]
