#!/usr/bin/env bash
# Runs one lm_experiment batch on a Slurm cluster: an array job of N tasks, each task one shard,
# and a merge job that starts when every task has succeeded (--dependency=afterok).
#   scripts/shards_slurm.sh [--shards N] [--sbatch 'SBATCH OPTIONS'] --out DIR [--] OPTIONS...
#     --shards N   array tasks, one shard each (default 10)
#     --sbatch S   extra sbatch options for both jobs, e.g. '--partition=short --time=01:00:00'
#     --out DIR    where the merged files go; the parts go to DIR.parts/part_K. Both must be on a
#                  file system every node sees, as must lm_experiment and the --world, --paper
#                  and --preset files
#     OPTIONS      lm_experiment's batch options (--trials, --kinds, --sweep, ...)
# Prints the two job ids. LM_EXPERIMENT names the lm_experiment to run (default: the workspace's,
# else the one on PATH); it is passed to the jobs as an absolute path. Each task runs its shard
# with --jobs set to its --cpus-per-task (default 1).
# Slurm runs this same script for the tasks ('shard' and 'merge' as its first argument).
set -euo pipefail

case ${1:-} in
  shard)
    # shard N PARTS OPTIONS...: the task's part of the batch.
    n=$2 parts=$3
    shift 3
    k=${SLURM_ARRAY_TASK_ID:?shard runs as a Slurm array task}
    exec "${LM_EXPERIMENT}" "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet --shard "${k}/${n}" \
      --out "${parts}/part_${k}"
    ;;
  merge)
    # merge N PARTS OUT: every part into OUT, then the parts go (the tasks' logs stay).
    n=$2 parts=$3 out=$4
    dirs=()
    for k in $(seq 1 "${n}"); do
      dirs+=("${parts}/part_${k}")
    done
    "${LM_EXPERIMENT}" merge "${dirs[@]}" --out "${out}"
    rm -rf "${dirs[@]}"
    exit 0
    ;;
esac

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
default_exe=${LM_NAV_WS:-${repo}/.ws}/devel/lib/lm_nav/lm_experiment
[ -x "${default_exe}" ] || default_exe=$(command -v lm_experiment || echo lm_experiment)
exe=${LM_EXPERIMENT:-${default_exe}}
shards=10
extra=""
out=""
options=()
while [ $# -gt 0 ]; do
  case $1 in
    --shards) shards=$2; shift 2 ;;
    --sbatch) extra=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; options+=("$@"); break ;;
    *) options+=("$1"); shift ;;
  esac
done
# shellcheck source=shard_options.sh
source "${repo}/scripts/shard_options.sh"
batch_options shards_slurm.sh "${options[@]}" || exit 2
if [ -z "${out}" ]; then
  echo "shards_slurm.sh: --out DIR is needed (see the comment at the top of the script)" >&2
  exit 2
fi
if ! [[ "${shards}" =~ ^[1-9][0-9]*$ ]]; then
  echo "shards_slurm.sh: --shards '${shards}': expected a positive integer" >&2
  exit 2
fi
command -v sbatch > /dev/null || { echo "shards_slurm.sh: sbatch (Slurm) is not on PATH" >&2; exit 2; }
# Absolute paths: the jobs start in other folders, on other nodes.
exe=$(cd "$(dirname "${exe}")" 2> /dev/null && pwd)/$(basename "${exe}")
mkdir -p "$(dirname "${out}")"
out=$(cd "$(dirname "${out}")" && pwd)/$(basename "${out}")
parts="${out}.parts"
rm -rf "${parts}"
mkdir -p "${parts}"
export LM_EXPERIMENT=${exe}
read -r -a sbatch_extra <<< "${extra}"
script=${repo}/scripts/shards_slurm.sh
array=$(sbatch --parsable "${sbatch_extra[@]}" --job-name=lm_shards --array="1-${shards}" \
  --output="${parts}/slurm_%a.log" --export=ALL "${script}" shard "${shards}" "${parts}" "${options[@]}")
array=${array%%;*}
merge=$(sbatch --parsable "${sbatch_extra[@]}" --job-name=lm_merge --dependency="afterok:${array}" \
  --output="${out}.merge.log" --export=ALL "${script}" merge "${shards}" "${parts}" "${out}")
echo "shards: job ${array} (${shards} array tasks); merge: job ${merge%%;*}, into ${out}"
