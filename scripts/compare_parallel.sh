#!/usr/bin/env bash
# One sweep's shards through GNU parallel, on this machine or on several over ssh, then the
# merge (docs/COMPARE.md, "Sweeps across machines"). Shard K runs
#   shadowlab compare COMPARE_OPTIONS --shard K/N --out DIR/shard-K
# and scripts/compare_merge.sh joins DIR/shard-1 .. shard-N into DIR/report on this machine.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

usage() {
    cat <<EOF
usage: scripts/compare_parallel.sh --shards N --dir DIR [options] [-- COMPARE_OPTIONS...]

Runs \`shadowlab compare COMPARE_OPTIONS --shard K/N --out DIR/shard-K\` for K = 1..N with
GNU parallel, then merges the shards into DIR/report. Running the same command again resumes
every shard and merges again.
  --shards N            how many shards to cut the sweep into
  --dir DIR             where shard-1 .. shard-N, shards.joblog and report/ go
  --jobs J              shards at once on each machine (default 1: shards sharing a device
                        would share its time, and their timings would not be the device's)
  --sshlogin LOGINS     machines for parallel's --sshlogin (repeatable; comma-separated;
                        ':' is this machine); default: this machine only
  --sshloginfile FILE   machines from a file, as parallel's --sshloginfile (repeatable)
  --shared              DIR is on a file system every machine shares: results stay where they
                        are written (default: each remote shard is copied back with rsync)
  --shadowlab BIN       the binary (default: $root/build/apps/shadowlab/shadowlab)
  -h, --help            this text
Every machine needs this checkout and its build at the same path as here, and a remote one
ssh without a password, rsync and perl; DIR, BIN and the current directory are used by the
same absolute paths there (docs/COMPARE.md, "Sweeps across machines").
COMPARE_OPTIONS go to every shard (--sweep, --scene, --size, --device, --retry-failed, ...);
--png-plots goes to the merge too. --shard, --out and --merge are this script's to set.
Exit 0: every shard and the merge succeeded; 1: a shard or the merge failed, or a run of the
sweep failed (each named); 2: a usage error or a missing prerequisite, nothing run.
EOF
}
die() { echo "compare_parallel: $*" >&2; exit 2; }
# One word for a POSIX shell, local or remote (parallel takes the command as shell text),
# quoted only where it needs to be, so that the joblog's commands read as one would type them.
sq() {
    if [[ -n $1 && $1 != *[^A-Za-z0-9_./=:,+@%-]* ]]; then printf '%s' "$1"
    else printf "'%s'" "${1//\'/\'\\\'\'}"; fi
}

n="" dir="" jobs=1 shared=0 bin=$root/build/apps/shadowlab/shadowlab logins=() opts=()
while (($#)); do
    case $1 in
        -h | --help) usage; exit 0 ;;
        --shards)
            [[ ${2-} =~ ^[1-9][0-9]*$ ]] || die "--shards needs a whole number of 1 or more."
            n=$2; shift 2 ;;
        --dir) [[ -n ${2-} ]] || die "--dir needs a directory."; dir=$2; shift 2 ;;
        --jobs)
            [[ ${2-} =~ ^[1-9][0-9]*$ ]] || die "--jobs needs a whole number of 1 or more."
            jobs=$2; shift 2 ;;
        --sshlogin | -S)
            [[ -n ${2-} ]] || die "$1 needs a login."; logins+=(--sshlogin "$2"); shift 2 ;;
        --sshloginfile)
            [[ -f ${2-} ]] || die "--sshloginfile needs an existing file, got '${2-}'."
            logins+=(--sshloginfile "$2"); shift 2 ;;
        --shared) shared=1; shift ;;
        --shadowlab) [[ -n ${2-} ]] || die "--shadowlab needs a path."; bin=$2; shift 2 ;;
        --) shift; opts=("$@"); break ;;
        *) die "unknown option '$1' (compare's options go after --; see --help)." ;;
    esac
done
[[ -n $n ]] || die "--shards N is required (see --help)."
[[ -n $dir ]] || die "--dir DIR is required (see --help)."
merge_opts=()
for o in "${opts[@]}"; do
    case $o in
        --shard | --out | --merge) die "'$o' is set by this script; give --shards and --dir instead." ;;
        --png-plots) merge_opts=(--png-plots) ;;
    esac
done
parallel --version 2>/dev/null | grep -q '^GNU parallel' ||
    die "GNU parallel is not installed (Debian: apt-get install parallel; moreutils' parallel is another program)."
[[ -x $bin ]] || die "'$bin' is not an executable: build first (scripts/build.sh) or pass --shadowlab."
# Absolute paths: a remote shard runs in --workdir "$PWD" and writes to DIR by the same path.
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
mkdir -p "$dir" || die "cannot make '$dir'."
dir=$(cd "$dir" && pwd)

cmd=$(sq "$bin")" compare"
for o in "${opts[@]}"; do cmd+=" $(sq "$o")"; done
cmd+=" --shard {}/$n --out $(sq "$dir")/shard-{}"
# --line-buffer and the tag: every shard's progress lines as they come, each with its shard.
# --return fetches a remote shard's directory (rsync, by its absolute path) when it ends,
# failed or not, so that the merge sees what it measured; parallel skips it for ':'.
par=(parallel --will-cite --jobs "$jobs" --joblog "$dir/shards.joblog" --line-buffer
     --tagstring "[shard {}/$n]" --workdir "$PWD" "${logins[@]}")
if ((${#logins[@]} && !shared)); then par+=(--return "$dir/shard-{}"); fi
"${par[@]}" "$cmd" ::: $(seq 1 "$n")
prc=$?

# The joblog's columns: Seq Host Starttime JobRuntime Send Receive Exitval Signal Command;
# Seq is the input's position, which is K.
bad=0
failed=$(awk -F'\t' 'NR > 1 && ($7 != 0 || $8 != 0) {
    printf "shard %s/'"$n"' on %s exited with %s%s\n", $1, $2, $7, ($8 != 0 ? " (signal " $8 ")" : "")
}' "$dir/shards.joblog" 2>/dev/null)
if [[ -n $failed ]]; then
    while IFS= read -r line; do echo "compare_parallel: $line; its output is above, tagged." >&2; done <<<"$failed"
    bad=1
elif ((prc != 0)); then
    echo "compare_parallel: GNU parallel exited with $prc." >&2
    bad=1
fi
bash "$root/scripts/compare_merge.sh" --shards "$n" --dir "$dir" --shadowlab "$bin" "${merge_opts[@]}" || bad=1
if ((bad)); then
    what="nothing was merged"
    [[ -f $dir/report/results.json ]] && what="the report of what was measured is $dir/report"
    echo "compare_parallel: not every shard succeeded; $what; the same command resumes." >&2
else
    echo "compare_parallel: $n shard(s) merged into $dir/report"
fi
exit $bad
