#!/usr/bin/env bash
# Mutation testing: every seeded bug in tests/mutants/ must make a test fail. Clones HEAD into
# a temporary folder, builds it once, checks that the tests the mutants name pass there, then
# per mutant applies its patch, rebuilds what its tests need, runs them and reverts the sources:
# killed (a test failed), survived (all passed: a test is missing) or broken (the patch does not
# apply or build, or its regex names no test). Prints a table; exits 1 unless every mutant was
# killed, 2 on a usage or setup error.
#   bash scripts/mutate.sh [--keep] [NAME...]     NAME: 07, 07-spp32-bit-order or spp32-bit-order
# A patch (tests/mutants/NN-name.patch, made by git diff) starts with a header that git apply
# ignores: `Mutant: <the bug>`, `Tests: <ctest -R regex>`, optionally `Targets: <cmake targets>`
# (default: the test binaries the regex runs). --keep leaves the clone, its build and the logs.
# SHADOWLAB_MUTATE_BUILD_ARGS: extra CMake arguments; TMPDIR: where the clone goes.
set -uo pipefail
die() { echo "mutate.sh: $*" >&2; exit 2; }
root=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel 2>/dev/null) ||
    die "$(dirname "$0")/.. is not a git checkout."
keep=0 names=()
for arg in "$@"; do
    case $arg in
    --keep) keep=1 ;;
    -h | --help) sed -n '2,12s/^# \?//p' "$0"; exit 0 ;;
    -*) die "unknown option '$arg' (usage: scripts/mutate.sh [--keep] [NAME...])." ;;
    *) names+=("$arg") ;;
    esac
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}

work=$(mktemp -d "${TMPDIR:-/tmp}/shadowlab-mutate.XXXXXX") ||
    die "cannot create a temporary folder in ${TMPDIR:-/tmp}."
src=$work/shadowlab build=$work/build logs=$work/logs
finish() { if ((keep)); then echo "kept $work (clone, build, logs/)"; else rm -rf "$work"; fi; }
trap finish EXIT
trap 'exit 130' INT TERM
mkdir -p "$logs"
head=$(git -C "$root" rev-parse HEAD)
{ git clone -q "$root" "$src" && git -C "$src" checkout -q --detach "$head"; } 2>"$logs/clone" ||
    die "cannot clone $root into $work: $(tail -1 "$logs/clone")"
[[ -z $(git -C "$root" status --porcelain) ]] ||
    echo "note: $root has uncommitted changes; the clone tests HEAD ($head) without them."
# Scene files name third-party models relative to ../shared beside the checkout.
[[ -d $root/../shared ]] && ln -s "$(cd "$root/../shared" && pwd)" "$work/shared"

# The mutants asked for, as patch paths in the clone.
shopt -s nullglob
patches=()
if ((${#names[@]} == 0)); then
    patches=("$src"/tests/mutants/*.patch)
    ((${#patches[@]})) || die "tests/mutants/ holds no patch at $head."
fi
for n in "${names[@]}"; do
    n=${n%.patch}
    d=$src/tests/mutants
    mapfile -t m < <(printf '%s\n' "$d/$n.patch" "$d/$n"-*.patch "$d"/[0-9][0-9]-"$n".patch |
        while read -r f; do [[ -f $f ]] && echo "$f"; done | sort -u)
    ((${#m[@]} == 1)) || die "'$n' names ${#m[@]} mutants in tests/mutants/, not exactly one."
    patches+=("${m[0]}")
done
field() { sed -n "/^diff --git/q; s/^$2: *//p" "$1" | head -n 1; }

# The test binaries (build targets) the tests matching a regex run.
targets_for() {
    ctest --test-dir "$build" -N -V -R "$1" 2>/dev/null |
        sed -nE "s|^[0-9]+: Test command: ${build//|/\\|}/(.*/)?([^/ ]+)( .*)?$|\2|p" |
        sort -u | xargs
}
# The numbers of the tests a regex matches, one a line (none for a regex CMake cannot compile).
tests_of() {
    ctest --test-dir "$build" -N -R "$1" 2>/dev/null | sed -nE 's/^ *Test +#([0-9]+): .*/\1/p'
}
# The first test a ctest log reports as failed, not run or timed out.
first_failure() {
    sed -nE 's/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: ([^ ]+) .*\*\*\*.*/\1/p' "$1" | head -n 1
}

cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
if command -v ccache >/dev/null; then
    cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
    # Paths relative to the temporary folder and no working directory in the hash: the next
    # run's clone, in another folder, finds this one's objects.
    export CCACHE_BASEDIR=$work CCACHE_NOHASHDIR=1
fi
read -ra extra <<<"${SHADOWLAB_MUTATE_BUILD_ARGS:-}"
start=$SECONDS
echo "building $head in $work ..."
{ cmake -S "$src" -B "$build" -G Ninja "${cmake_args[@]}" "${extra[@]}" &&
    cmake --build "$build" -j"$(nproc)"; } >"$logs/build" 2>&1 ||
    { tail -n 15 "$logs/build" >&2; die "the unmutated clone does not build (above: its end)."; }

# Every mutant's tests must pass without it: a test failing anyway would kill every mutant. The
# tests go by number: CMake's regular expressions take at most 9 groups, too few for a union.
run_tests=(ctest --test-dir "$build" --output-on-failure --no-tests=error)
mapfile -t numbers < <(for p in "${patches[@]}"; do
    re=$(field "$p" Tests)
    [[ -z $re ]] || tests_of "$re"
done | sort -nu)
if ((${#numbers[@]})); then
    echo "running the mutants' ${#numbers[@]} tests without a mutant ..."
    "${run_tests[@]}" -I "0,0,0,$(IFS=,; echo "${numbers[*]}")" >"$logs/baseline" 2>&1
    rc=$?
    failed=$(sed -nE 's/^[[:space:]]+[0-9]+ - ([^ ]+) .*/\1/p' "$logs/baseline" | xargs)
    if ((rc != 0)); then
        echo "mutate.sh: without any mutant these tests fail: ${failed:-see $logs/baseline}." >&2
        die "a mutant's result would mean nothing; fix them first."
    fi
fi
echo "baseline build and tests: $((SECONDS - start)) s"

rows=() bad=0
for p in "${patches[@]}"; do
    name=$(basename "$p" .patch) t0=$SECONDS result="" detail=""
    re=$(field "$p" Tests) targets=$(field "$p" Targets)
    echo "== $name: $(field "$p" Mutant)"
    if [[ -z $re ]]; then
        result=broken detail="no 'Tests:' line in its header"
    elif [[ -z $(tests_of "$re") ]]; then
        result=broken detail="its Tests regex '$re' matches no test"
    elif ! git -C "$src" apply "$p" 2>"$logs/$name.apply"; then
        result=broken detail="does not apply: $(head -n 1 "$logs/$name.apply")"
    else
        [[ -n $targets ]] || targets=$(targets_for "$re")
        read -ra tl <<<"${targets:-all}"
        if ! cmake --build "$build" -j"$(nproc)" --target "${tl[@]}" >"$logs/$name.build" 2>&1; then
            result=broken detail="does not build: $(grep -m 1 'error:' "$logs/$name.build")"
            tail -n 10 "$logs/$name.build" | sed 's/^/   | /'
        elif "${run_tests[@]}" -R "$re" --stop-on-failure >"$logs/$name.test" 2>&1; then
            result=survived detail="every test of '$re' passed"
        else
            detail=$(first_failure "$logs/$name.test")
            if [[ -n $detail ]]; then
                result=killed
            else
                result=broken detail="ctest failed without naming a failing test"
            fi
        fi
    fi
    git -C "$src" checkout -q -- . && git -C "$src" clean -fdq ||
        die "cannot revert $name in $src; the later mutants would see it."
    [[ $result == killed ]] || bad=1
    rows+=("$(printf '%-36s %-9s %6d  %s' "$name" "$result" $((SECONDS - t0)) "${detail:0:200}")")
    echo "   $result after $((SECONDS - t0)) s: $detail"
done

echo
printf '%-36s %-9s %6s  %s\n' mutant result seconds "killed by (first failing test) / reason"
printf '%s\n' "${rows[@]}"
echo "total: $((SECONDS - start)) s on $(nproc) cores"
exit $bad
