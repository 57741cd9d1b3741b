#!/usr/bin/env bash
# Joins one sweep's shards, DIR/shard-1 .. DIR/shard-N (each made by `shadowlab compare ...
# --shard K/N --out DIR/shard-K`), into DIR/report, and names every shard that is missing or
# incomplete. compare_parallel.sh runs it after its shards and compare_slurm.sh as its merge job
# (docs/COMPARE.md, "Sweeps across machines"). `shadowlab compare --merge` alone would join an
# incomplete set without complaint: its report is marked incomplete but its exit status is 0.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

usage() {
    cat <<EOF
usage: scripts/compare_merge.sh --shards N --dir DIR [--shadowlab BIN] [--png-plots]

Merges DIR/shard-1 .. DIR/shard-N into DIR/report with \`shadowlab compare --merge\`.
  --shards N       the N of the shards' --shard K/N
  --dir DIR        the directory holding shard-1 .. shard-N; the report goes to DIR/report
  --shadowlab BIN  the binary (default: $root/build/apps/shadowlab/shadowlab)
  --png-plots      PNG copies of the plots, as for compare
Exit 0: every run of the sweep is in DIR/report and none failed; 1: a shard is missing or
incomplete, a run failed, or the merge failed (each one said; the runs present are merged
all the same); 2: a usage error, nothing done.
EOF
}
die() { echo "compare_merge: $*" >&2; exit 2; }

n="" dir="" bin=$root/build/apps/shadowlab/shadowlab extra=()
while (($#)); do
    case $1 in
        -h | --help) usage; exit 0 ;;
        --shards)
            [[ ${2-} =~ ^[1-9][0-9]*$ ]] || die "--shards needs a whole number of 1 or more."
            n=$2; shift 2 ;;
        --dir) [[ -n ${2-} ]] || die "--dir needs a directory."; dir=$2; shift 2 ;;
        --shadowlab) [[ -n ${2-} ]] || die "--shadowlab needs a path."; bin=$2; shift 2 ;;
        --png-plots) extra+=(--png-plots); shift ;;
        *) die "unknown option '$1' (see --help)." ;;
    esac
done
[[ -n $n ]] || die "--shards N is required (see --help)."
[[ -n $dir ]] || die "--dir DIR is required (see --help)."
[[ -d $dir ]] || die "'$dir' is not a directory."
[[ -x $bin ]] || die "'$bin' is not an executable: build first (scripts/build.sh) or pass --shadowlab."

# Every shard is looked at before the merge, so one run names every missing or incomplete
# shard rather than the first; results.json is written by nlohmann::json with indent 1, so its
# top-level keys start with one space.
bad=0 dirs=()
for ((k = 1; k <= n; ++k)); do
    d=$dir/shard-$k
    if [[ ! -f $d/results.json ]]; then
        echo "compare_merge: shard $k/$n left no results ($d/results.json is missing)." >&2
        bad=1; continue
    fi
    # A directory left by a sharding into another N would hold other runs of the same sweep.
    if ((n > 1)) && ! grep -q "\"shard\": \"$k/$n\"" "$d/results.json"; then
        echo "compare_merge: $d is not shard $k/$n (its header names another --shard); it is left out." >&2
        bad=1; continue
    fi
    if ! grep -q '^ "complete": true' "$d/results.json"; then
        echo "compare_merge: shard $k/$n is incomplete ($d); running its command again resumes it." >&2
        bad=1
    fi
    dirs+=("$d")
done
((${#dirs[@]})) || { echo "compare_merge: no shard of $dir to merge." >&2; exit 1; }

# The merge exits 1 both when it fails and when the sweep has failed runs (which it reports):
# its "merged ..." line tells the two apart.
out=$("$bin" compare --merge "${dirs[@]}" --out "$dir/report" "${extra[@]}" 2>&1)
rc=$?
printf '%s\n' "$out"
if ! grep -q '^merged ' <<<"$out"; then
    echo "compare_merge: the merge into $dir/report failed (exit $rc)." >&2
    exit 1
fi
((rc == 0)) || bad=1
exit $bad
