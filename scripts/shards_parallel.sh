#!/usr/bin/env bash
# Runs one lm_experiment batch as N shards with GNU parallel, on this machine's cores or on ssh
# hosts, then merges them: the same files and report as one run with the same options.
#   scripts/shards_parallel.sh [--shards N] [--sshlogin HOSTS] --out DIR [--] OPTIONS...
#     --shards N        parts (default: the number of local cores); each shard runs one thread
#     --sshlogin HOSTS  GNU parallel's --sshlogin: e.g. '4/alpha,4/beta' (jobs/host; this machine
#                       as 'localhost', not ':'); each host needs lm_experiment at the same path
#                       and rsync (the parts come back with --return), and --world, --paper and
#                       --preset files at the same paths
#     --out DIR         where the merged files go (lm_experiment merge --out)
#     OPTIONS           lm_experiment's batch options (--trials, --kinds, --sweep, ...)
# The shards' parts are kept in DIR.parts (removed once the merge has succeeded). LM_EXPERIMENT
# names the lm_experiment to run (default: the workspace's, else the one on PATH). The merged
# report goes to standard output; exit status 0 when every shard and the merge succeeded.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
default_exe=${LM_NAV_WS:-${repo}/.ws}/devel/lib/lm_nav/lm_experiment
[ -x "${default_exe}" ] || default_exe=$(command -v lm_experiment || echo lm_experiment)
exe=${LM_EXPERIMENT:-${default_exe}}
shards=$(nproc)
hosts=""
out=""
options=()
while [ $# -gt 0 ]; do
  case $1 in
    --shards) shards=$2; shift 2 ;;
    --sshlogin) hosts=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; options+=("$@"); break ;;
    *) options+=("$1"); shift ;;
  esac
done
# shellcheck source=shard_options.sh
source "${repo}/scripts/shard_options.sh"
batch_options shards_parallel.sh "${options[@]}" || exit 2
if [ -z "${out}" ]; then
  echo "shards_parallel.sh: --out DIR is needed (see the comment at the top of the script)" >&2
  exit 2
fi
if ! [[ "${shards}" =~ ^[1-9][0-9]*$ ]]; then
  echo "shards_parallel.sh: --shards '${shards}': expected a positive integer" >&2
  exit 2
fi
# A ':' (this machine) among ssh hosts would run its jobs in a temporary folder whose part is not
# returned: name this machine as an ssh host instead, or leave --sshlogin out for local cores.
if [[ ",${hosts}," =~ ,([0-9]+/)?:, ]]; then
  echo "shards_parallel.sh: --sshlogin '${hosts}': ':' cannot be mixed with --return; name this machine as an ssh host (e.g. localhost)" >&2
  exit 2
fi
command -v parallel > /dev/null || { echo "shards_parallel.sh: GNU parallel is not installed" >&2; exit 2; }

parts="${out%/}.parts"
rm -rf "${parts}"
mkdir -p "${parts}"
remote=()
if [ -n "${hosts}" ]; then
  # Each job in a fresh folder on its host; its part comes back into ${parts}, then goes.
  remote=(--sshlogin "${hosts}" --workdir ... --return "part_{}" --cleanup)
fi
# -q: the options reach lm_experiment as given (no shell re-splitting of ';' or spaces). The
# shards' one-line notes go to standard error; standard output is the merged report only.
(cd "${parts}" && parallel --will-cite --halt now,fail=1 -q "${remote[@]}" \
  "${exe}" "${options[@]}" --jobs 1 --quiet --shard "{}/${shards}" --out "part_{}" \
  ::: $(seq 1 "${shards}")) >&2
dirs=()
for k in $(seq 1 "${shards}"); do
  dirs+=("${parts}/part_${k}")
done
"${exe}" merge "${dirs[@]}" --out "${out}"
rm -rf "${parts}"
