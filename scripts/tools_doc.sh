#!/usr/bin/env bash
# doc/tools.md's reference part is every tool's --help, as the tools print it, so that it cannot
# drift from them:
#   scripts/tools_doc.sh [--check] [BIN_DIR]   (default: the workspace's devel/lib/lm_nav)
# writes that part between its two marker lines; with --check, changes nothing and exits with 1
# (printing the difference) when the file is not what the tools print. LM_NAV_TOOLS_DOC names
# another copy of the file to check or write.
set -euo pipefail

export PATH=/usr/bin:/bin:${PATH}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
check=false
if [ "${1:-}" = --check ]; then
  check=true
  shift
fi
bin=${1:-${LM_NAV_WS:-${repo}/.ws}/devel/lib/lm_nav}
doc=${LM_NAV_TOOLS_DOC:-${repo}/doc/tools.md}
begin='<!-- BEGIN: written by scripts/tools_doc.sh from each tool'"'"'s --help; edit the tools, not this -->'
end='<!-- END: written by scripts/tools_doc.sh -->'

generated() {
  echo "${begin}"
  for cmd in "lm_world" "lm_world generate" "lm_world show" "lm_route" "lm_trial" "lm_experiment" \
    "lm_experiment merge" "lm_colony" "lm_colony merge" "lm_camera_survey" "lm_wire_survey" "lm_benchmark"; do
    local tool=${cmd%% *} sub=${cmd#* }
    [ "${sub}" = "${cmd}" ] && sub=""
    printf '\n### `%s --help`\n\n```text\n' "${cmd}"
    # shellcheck disable=SC2086
    "${bin}/${tool}" ${sub} --help
    printf '```\n'
  done
  echo
  echo "${end}"
}

grep -qxF "${begin}" "${doc}" || { echo "tools_doc.sh: ${doc} has no line '${begin}'" >&2; exit 2; }
new=$(mktemp "${TMPDIR:-/tmp}/tools_doc_XXXXXX")
trap 'rm -f "${new}"' EXIT
{
  sed -n "1,/^$(printf '%s' "${begin}" | sed 's/[][\.*^$/]/\\&/g')\$/p" "${doc}" | sed '$d'
  generated
  sed -n "/^$(printf '%s' "${end}" | sed 's/[][\.*^$/]/\\&/g')\$/,\$p" "${doc}" | sed '1d'
} > "${new}"
if ${check}; then
  if ! diff -u "${doc}" "${new}"; then
    echo "tools_doc.sh: ${doc} is not what the tools print; run scripts/tools_doc.sh" >&2
    exit 1
  fi
  exit 0
fi
cp "${new}" "${doc}.tmp" && mv "${doc}.tmp" "${doc}"
