#!/usr/bin/env bash
# The generated bash completion (packaging/gen-completion.sh) proposes what a user expects:
# sub-commands, a command's actions, its options, and file names where a file goes.
#   check_completion.sh <completion file>
set -uo pipefail
source "$1" || { echo "FAIL: cannot source $1"; exit 1; }
fails=0
# complete_line "<words...>" → the candidates for the last word (which may be empty).
complete_line() {
  read -r -a COMP_WORDS <<<"$1"
  [[ $1 == *" " ]] && COMP_WORDS+=("")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  _facecloner facecloner "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]:-}"
  printf '%s\n' "${COMPREPLY[@]}" | sort
}
expect() {  # expect "<line>" <word that must be proposed>...
  local line=$1 got; shift
  got=$(complete_line "$line")
  for w in "$@"; do
    grep -qxF -- "$w" <<<"$got" || { echo "FAIL: '$line<TAB>' lacks '$w' (got: $(tr '\n' ' ' <<<"$got"))"; fails=$((fails + 1)); }
  done
}
expect_not() {
  local line=$1 got; shift
  got=$(complete_line "$line")
  for w in "$@"; do
    grep -qxF -- "$w" <<<"$got" && { echo "FAIL: '$line<TAB>' proposes '$w'"; fails=$((fails + 1)); }
  done
  return 0
}
expect "facecloner " rig mesh detect track clone --help --version
expect "facecloner r" rig
expect_not "facecloner r" mesh track
expect "facecloner rig " init widths deform info
expect "facecloner rig init --" --rule --sigma --landmarks --help
expect "facecloner track --me" --method
expect_not "facecloner track --me" --rule
expect "facecloner evaluate-pose --sp" --split
# detect takes an image first as well as its actions: both are proposed.
workdir=$(mktemp -d)
touch "$workdir/face.png"
pushd "$workdir" >/dev/null
expect "facecloner detect " eval train face.png
popd >/dev/null
rm -rf "$workdir"
[ "$(complete_line "facecloner rig init " | grep -c .)" -eq 0 ] ||
  { echo "FAIL: 'rig init <TAB>' should leave the file names to readline"; fails=$((fails + 1)); }
echo "check_completion.sh: $fails failure(s)"
[ $fails -eq 0 ]
