#!/usr/bin/env bash
# The bash completion (share/bash-completion/aerod): bash -n accepts it;
# sourced in a clean bash (without the bash-completion package's helpers,
# and with them when installed), "aerod ch" offers check, and "aerod check --"
# and "aerod serve --" offer every long option the binary's --help prints.
# usage: test_completion.sh AEROD REPO_ROOT
set -euo pipefail
aerod=$1
comp=$2/share/bash-completion/aerod
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

bash -n "$comp" || fail "bash -n $comp"

# COMPREPLY for the words given (the last one is completed), one per line.
complete_words() {
    local helpers=$1
    shift
    bash --norc --noprofile -c '
        helpers=$1 comp=$2; shift 2
        if [ "$helpers" = yes ]; then . /usr/share/bash-completion/bash_completion; fi
        . "$comp"
        COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
        COMP_LINE="$*"; COMP_POINT=${#COMP_LINE}
        _aerod aerod "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
        printf "%s\n" "${COMPREPLY[@]}"' _ "$helpers" "$comp" "$@"
}

modes=(no)
if [ -r /usr/share/bash-completion/bash_completion ]; then
    modes+=(yes)
else
    echo "bash-completion not installed: only the completion on its own is tried"
fi
for m in "${modes[@]}"; do
    got=$(complete_words "$m" aerod ch)
    [ "$got" = check ] || fail "[$m] 'aerod ch' offers '$got', not check"
    got=$(complete_words "$m" aerod '')
    for c in analyze validate render import check serve --version; do
        grep -qx -- "$c" <<<"$got" || fail "[$m] 'aerod ' does not offer $c"
    done
    for sub in check serve; do
        got=$(complete_words "$m" aerod "$sub" --)
        for o in $("$aerod" "$sub" --help | grep -o -- '--[a-z][a-z-]*' | sort -u); do
            grep -qx -- "$o" <<<"$got" || fail "[$m] 'aerod $sub --' does not offer $o"
        done
    done
    got=$(complete_words "$m" aerod check --format '')
    [ "$(sort <<<"$got" | tr '\n' ' ')" = "github json junit text " ] ||
        fail "[$m] check --format offers '$got'"
    got=$(complete_words "$m" aerod analyze --table d)
    [ "$got" = drag ] || fail "[$m] analyze --table d offers '$got'"
done

[ "$fails" -eq 0 ] && echo "completion: all passed"
exit $((fails > 0))
