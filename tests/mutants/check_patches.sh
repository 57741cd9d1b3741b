#!/usr/bin/env bash
# ctest mutants_apply: every tests/mutants/NN-name.patch applies to the source tree SRC (git
# apply --check) and has the `Mutant:` and `Tests:` lines before its first `diff --git`.
# Exit 0: all do; 1: one does not (each named); 77: SRC is no git checkout (skipped).
#   bash tests/mutants/check_patches.sh SRC
set -uo pipefail
src=${1:?usage: check_patches.sh SOURCE_DIR}
dir=$(cd "$(dirname "$0")" && pwd)
top=$(git -C "$src" rev-parse --show-toplevel 2>/dev/null)
if [[ -z $top || $(cd "$top" && pwd -P) != $(cd "$src" && pwd -P) ]]; then
    echo "skipped: $src is not a git checkout, so there is nothing to apply the patches to."
    exit 77
fi
shopt -s nullglob
patches=("$dir"/*.patch)
((${#patches[@]})) || { echo "$dir holds no patch."; exit 1; }
fail=0
for p in "${patches[@]}"; do
    name=$(basename "$p")
    [[ $name =~ ^[0-9]{2}-[a-z0-9-]+\.patch$ ]] ||
        { echo "$name: not named NN-short-name.patch."; fail=1; }
    for key in Mutant Tests; do
        [[ -n $(sed -n "/^diff --git/q; s/^$key: *\(.\)/\1/p" "$p") ]] ||
            { echo "$name: no '$key:' line before its first 'diff --git'."; fail=1; }
    done
    if ! out=$(git -C "$top" apply --check "$p" 2>&1); then
        echo "$name no longer applies to $top: ${out%%$'\n'*}"
        fail=1
    fi
done
((fail)) || echo "${#patches[@]} patches apply to $top and have their headers."
exit $fail
