#!/usr/bin/env bash
# ctest compare_parallel: scripts/compare_parallel.sh (GNU parallel, two local shards at once)
# and scripts/compare_slurm.sh (three array tasks, run here by a stand-in sbatch) must merge
# into the report one unsharded `shadowlab compare` writes, apart from the timings; the
# parallel script must name a failing shard; the Slurm script must pass bash -n.
#   bash tests/compare/compare_parallel_test.sh SOURCE_DIR SHADOWLAB_BINARY WORK_DIR
# Exit 0: all hold; 1: one does not (said). A missing GNU parallel fails: scripts/setup.sh
# installs it, and CI (.ci/run -> scripts/test.sh) runs setup.sh first.
set -uo pipefail
src=${1:?usage: compare_parallel_test.sh SOURCE_DIR SHADOWLAB_BINARY WORK_DIR}
bin=${2:?usage: compare_parallel_test.sh SOURCE_DIR SHADOWLAB_BINARY WORK_DIR}
work=${3:?usage: compare_parallel_test.sh SOURCE_DIR SHADOWLAB_BINARY WORK_DIR}
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
# ctest gives the test its own cache; by hand, one under WORK, so ~/.cache stays untouched.
cache=${SHADOWLAB_CACHE:-$work/cache}
fail() { echo "FAIL: $*" >&2; exit 1; }

parallel --version 2>/dev/null | grep -q '^GNU parallel' ||
    fail "GNU parallel is not installed; scripts/setup.sh installs it (Debian package parallel)."
# WORK is emptied first; a directory this test did not make is refused rather than deleted.
[[ ! -e $work || -f $work/.compare_parallel_test ]] ||
    fail "$work exists and was not made by this test; give a new directory."
rm -rf "$work"
{ mkdir -p "$work/bin" && touch "$work/.compare_parallel_test"; } || fail "cannot make $work."
cd "$work" || exit 1

# Two views, five configurations: ten runs, a few seconds on two cores. Relative --sweep
# paths, as a user types them, go through the scripts' --workdir / --chdir.
cat >sweep.json <<EOF
{"scenes": ["default", "$src/assets/scenes/stress/default_dueling.json"], "sizes": ["64x36"],
 "frames": 2, "warmup": 1, "truth_rays": 4, "configurations": [
  {"name": "izb", "technique": "izb", "sweep": {"izb.grid": [128, 256]}},
  {"name": "sm", "technique": "shadowmap", "sweep": {"shadowmap.resolution": [256, 512]}},
  {"name": "csm", "technique": "cascades", "set": {"cascades.count": 2, "cascades.resolution": 256}}]}
EOF
runs=10

# The shards get reference caches of their own, so they trace their references themselves;
# the two parallel shards, which run at once, share theirs (each writer has its own temporary,
# metrics::atomicTempPath, so writing one entry at once must work).
SHADOWLAB_CACHE=$cache/full "$bin" compare --sweep sweep.json --out full >full.log 2>&1 ||
    fail "the unsharded compare failed (exit $?; $work/full.log)."

# results.csv as one line per record, fields joined by '|', with every timing column's value
# replaced by '<time>'. RFC 4180 (quoted fields may hold commas, quotes and line breaks) is
# parsed character by character. Timing columns, by their header: *_ms (technique_ms,
# technique_min_ms, technique_max_ms, frame_ms, frame_p95_ms, ...) and *_cv (frame_cv).
normalized() {
    LC_ALL=C awk -v RS='\001' -v timing_out="$2" '
    function emit() {
        if (rec == 0) { name[nf] = f; if (f ~ /_ms$|_cv$/) { t[nf] = 1; printf "%s ", f >timing_out } }
        else if (t[nf]) f = "<time>"
        gsub(/\\/, "\\\\", f); gsub(/\|/, "\\|", f); gsub(/\n/, "\\n", f); gsub(/\r/, "\\r", f)
        line = line (nf ? "|" : "") f; ++nf; f = ""
    }
    {
        n = length($0); q = 0; f = ""; line = ""; nf = 0; rec = 0
        for (i = 1; i <= n; ++i) {
            c = substr($0, i, 1)
            if (q) { if (c == "\"" && substr($0, i + 1, 1) == "\"") { f = f c; ++i } else if (c == "\"") q = 0; else f = f c }
            else if (c == "\"") q = 1
            else if (c == ",") emit()
            else if (c == "\r" && substr($0, i + 1, 1) == "\n") { emit(); print line; line = ""; nf = 0; ++rec; ++i }
            else f = f c
        }
        if (q) { print "unterminated quoted field" >"/dev/stderr"; exit 1 }
        if (f != "" || nf) { emit(); print line }
    }' "$1"
}

# Joined equals unsharded: same header, same rows in the same order, every non-timing field
# equal as text (the numbers as results.json writes them, all 17 digits).
same_as_full() {  # label report_dir
    [[ -f $2/results.csv ]] || fail "$1: $2/results.csv was not written."
    normalized full/results.csv full.timing >full.norm || fail "full/results.csv does not parse."
    normalized "$2/results.csv" "$2.timing" >"$2.norm" || fail "$2/results.csv does not parse."
    [[ " $(cat full.timing)" == *" technique_ms "* && " $(cat full.timing)" == *" frame_ms "* ]] ||
        fail "results.csv has no technique_ms and frame_ms columns any more: update the timing rule here."
    head -1 full.norm | grep -q '|truth_all_mae|' || fail "results.csv has no truth_all_mae column."
    (($(wc -l <full.norm) == runs + 1)) || fail "full/results.csv has $(($(wc -l <full.norm) - 1)) rows, not $runs."
    diff -u full.norm "$2.norm" >"$2.diff" ||
        fail "$1: $2/results.csv differs from the unsharded one beyond timings ($(cat full.timing)):
$(head -40 "$2.diff")"
    echo "$1: $2/results.csv equals the unsharded one apart from $(cat full.timing)"
}

# Every shard measured some runs and none measured all: the sweep was really split.
split_check() {  # label dir shards
    local total=0 k c
    for ((k = 1; k <= $3; ++k)); do
        c=$(find "$2/shard-$k/runs" -name '*.json' 2>/dev/null | wc -l)
        ((c > 0 && c < runs)) || fail "$1: shard $k/$3 holds $c runs, not a part of the $runs."
        total=$((total + c))
    done
    ((total == runs)) || fail "$1: the shards hold $total runs together, not $runs."
}

# --- GNU parallel ------------------------------------------------------------------------
par=$src/scripts/compare_parallel.sh
bash "$par" >usage.log 2>&1
(($? == 2)) || fail "compare_parallel.sh without options must exit 2 (usage)."
bash "$par" --shards 2 --dir p -- --out x >usage.log 2>&1
(($? == 2)) || fail "compare_parallel.sh must refuse --out among compare's options with exit 2."
bash "$par" --help | grep -q -- '--sshlogin' || fail "compare_parallel.sh --help does not describe --sshlogin."

SHADOWLAB_CACHE=$cache/par bash "$par" --shards 2 --jobs 2 --dir par --shadowlab "$bin" \
    -- --sweep sweep.json >par.log 2>&1 || fail "compare_parallel.sh failed (exit $?):
$(tail -20 par.log)"
grep -q '^\[shard 2/2\]' par.log || fail "compare_parallel.sh did not tag the shards' output ($work/par.log)."
split_check parallel par 2
same_as_full parallel par/report

# A shard that fails (no such device) is named, and the whole exits non-zero.
SHADOWLAB_CACHE=$cache/full bash "$par" --shards 2 --jobs 2 --dir bad --shadowlab "$bin" \
    -- --sweep sweep.json --device no-such-device >bad.log 2>&1
rc=$?
((rc != 0 && rc != 2)) || fail "compare_parallel.sh exited $rc when both shards failed ($work/bad.log)."
for k in 1 2; do
    grep -q "compare_parallel: shard $k/2 on : exited with 1" bad.log ||
        fail "compare_parallel.sh did not name failed shard $k/2 ($work/bad.log)."
done
echo "parallel: failing shards are named, exit $rc"

# --- Slurm -------------------------------------------------------------------------------
slurm=$src/scripts/compare_slurm.sh
bash -n "$slurm" || fail "compare_slurm.sh does not parse (bash -n)."
# A stand-in for sbatch: runs each job at once (each array task in turn, with
# SLURM_ARRAY_TASK_ID and %a in --output), checks that the dependency names the array job,
# and refuses any option it does not know rather than ignore it.
cat >bin/sbatch <<'EOF'
#!/usr/bin/env bash
here=$(dirname "$0"); touch "$here/jobs"
array="" wrap="" out="" dir=. dep=""
for a; do
    case $a in
        --array=*) array=${a#*=} ;; --wrap=*) wrap=${a#*=} ;; --output=*) out=${a#*=} ;;
        --chdir=*) dir=${a#*=} ;; --dependency=*) dep=${a#*=} ;; --parsable | --job-name=*) ;;
        *) echo "sbatch stand-in: unexpected '$a'" >&2; exit 1 ;;
    esac
done
[[ -n $wrap && -n $out ]] || { echo "sbatch stand-in: no --wrap or --output" >&2; exit 1; }
if [[ -n $dep ]] && ! { [[ $dep =~ ^afterany:([0-9]+)$ ]] && grep -qx "${BASH_REMATCH[1]}" "$here/jobs"; }; then
    echo "sbatch stand-in: --dependency=$dep names no job submitted before" >&2; exit 1
fi
id=$((100 + $(wc -l <"$here/jobs"))); echo "$id" >>"$here/jobs"
tasks=(0)
if [[ $array =~ ^1-([0-9]+)$ ]]; then tasks=($(seq 1 "${BASH_REMATCH[1]}"))
elif [[ -n $array ]]; then echo "sbatch stand-in: --array=$array is not 1-N" >&2; exit 1; fi
for k in "${tasks[@]}"; do
    (cd "$dir" && SLURM_ARRAY_TASK_ID=$k sh -c "$wrap") >"${out//%a/$k}" 2>&1
    echo "$id ${dep:-array} task $k exit $?" >>"$here/exits"
done
echo "$id;stand-in"
EOF
chmod +x bin/sbatch
PATH=$work/bin:$PATH SHADOWLAB_CACHE=$cache/slurm bash "$slurm" --shards 3 --dir slurm \
    --shadowlab "$bin" -- --sweep sweep.json >slurm.log 2>&1 || fail "compare_slurm.sh failed (exit $?):
$(tail -20 slurm.log)"
(($(grep -c ' exit 0$' bin/exits) == 4 && $(wc -l <bin/exits) == 4)) ||
    fail "the Slurm jobs did not all succeed (three shards and the merge): $(cat bin/exits); logs in $work/slurm."
grep -q 'afterany:100 task 0 exit 0' bin/exits || fail "the merge job did not depend on the array job: $(cat bin/exits)."
split_check slurm slurm 3
same_as_full slurm slurm/report
echo "PASS"
