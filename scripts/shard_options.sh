# Sourced by the shard scripts (shards_parallel.sh, shards_slurm.sh). Each shard runs --quiet with
# the script's own --jobs, --shard and --out, and lm_experiment refuses an option given twice.
# batch_options SCRIPT OPTION...: sets the array `options` to the batch's own OPTIONs, --quiet
# dropped; returns 2, saying why, when one of them is the script's to set.
batch_options() {
  local script=$1 o
  shift
  options=()
  for o in "$@"; do
    case ${o} in
      --quiet) ;;
      --jobs | --jobs=* | --shard | --shard=* | --out=*)
        echo "${script}: ${o%%=*} is the script's to set (see the comment at the top of the script)" >&2
        return 2 ;;
      *) options+=("${o}") ;;
    esac
  done
}
