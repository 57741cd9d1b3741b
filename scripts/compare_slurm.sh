#!/usr/bin/env bash
# One sweep's shards as a Slurm job array, one array task per shard, and the merge as a job
# that waits for all of them (docs/COMPARE.md, "Sweeps across machines"). It submits
#   sbatch --array=1-N ... --wrap 'shadowlab compare ... --shard $SLURM_ARRAY_TASK_ID/N ...'
#   sbatch --dependency=afterany:<array job> ... --wrap 'scripts/compare_merge.sh ...'
# and returns; the cluster runs them. --dry-run prints the two commands instead
# (JOBID: the id the first sbatch prints).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

usage() {
    cat <<EOF
usage: scripts/compare_slurm.sh --shards N --dir DIR [options] [-- COMPARE_OPTIONS...]

Submits \`shadowlab compare COMPARE_OPTIONS --shard K/N --out DIR/shard-K\` as array task K
of one Slurm job (K = 1..N), and scripts/compare_merge.sh, which joins them into DIR/report,
as a second job that starts when every task has ended.
  --shards N            how many shards (array tasks)
  --dir DIR             where shard-1 .. shard-N, their logs shard-K.log, merge.log and
                        report/ go; on a file system every node shares
  --sbatch OPTION       an sbatch option for both jobs, as one word (repeatable):
                        --sbatch --partition=gpu --sbatch --time=02:00:00
  --shard-sbatch OPTION an sbatch option for the array tasks only: --shard-sbatch --gres=gpu:1
  --shadowlab BIN       the binary (default: $root/build/apps/shadowlab/shadowlab)
  --dry-run             print the two sbatch commands, submit nothing
  -h, --help            this text
Every node needs this checkout and its build at the same path, and DIR by the same path.
COMPARE_OPTIONS go to every shard; --png-plots goes to the merge too. --shard, --out and
--merge are this script's to set.
Exit 0: both jobs submitted (their ids are printed); 1: sbatch refused one; 2: a usage error
or a missing prerequisite, nothing submitted.
EOF
}
die() { echo "compare_slurm: $*" >&2; exit 2; }
# One word for sh (sbatch --wrap runs its text under #!/bin/sh), quoted only where it needs
# to be, so that --dry-run and the job's command read as one would type them.
sq() {
    if [[ -n $1 && $1 != *[^A-Za-z0-9_./=:,+@%-]* ]]; then printf '%s' "$1"
    else printf "'%s'" "${1//\'/\'\\\'\'}"; fi
}

n="" dir="" bin=$root/build/apps/shadowlab/shadowlab dry=0 both=() shard_only=() opts=()
while (($#)); do
    case $1 in
        -h | --help) usage; exit 0 ;;
        --shards)
            [[ ${2-} =~ ^[1-9][0-9]*$ ]] || die "--shards needs a whole number of 1 or more."
            n=$2; shift 2 ;;
        --dir) [[ -n ${2-} ]] || die "--dir needs a directory."; dir=$2; shift 2 ;;
        --sbatch) [[ ${2-} == -* ]] || die "--sbatch needs an sbatch option such as --partition=gpu."
            both+=("$2"); shift 2 ;;
        --shard-sbatch) [[ ${2-} == -* ]] || die "--shard-sbatch needs an sbatch option such as --gres=gpu:1."
            shard_only+=("$2"); shift 2 ;;
        --shadowlab) [[ -n ${2-} ]] || die "--shadowlab needs a path."; bin=$2; shift 2 ;;
        --dry-run) dry=1; shift ;;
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
((dry)) || command -v sbatch >/dev/null || die "sbatch is not on PATH (Slurm's client; Debian: slurm-client)."
[[ -x $bin ]] || die "'$bin' is not an executable: build first (scripts/build.sh) or pass --shadowlab."
# Absolute paths, since the jobs run on other nodes; DIR must exist for Slurm's log files.
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
mkdir -p "$dir" || die "cannot make '$dir'."
dir=$(cd "$dir" && pwd)

# $SLURM_ARRAY_TASK_ID is left for the task's shell to expand: it is the K of each task.
task=$(sq "$bin")" compare"
for o in "${opts[@]}"; do task+=" $(sq "$o")"; done
# shellcheck disable=SC2016
task+=' --shard "$SLURM_ARRAY_TASK_ID"/'"$n"' --out '"$(sq "$dir")"'/shard-"$SLURM_ARRAY_TASK_ID"'
merge="bash $(sq "$root/scripts/compare_merge.sh") --shards $n --dir $(sq "$dir") --shadowlab $(sq "$bin")"
for o in "${merge_opts[@]}"; do merge+=" $o"; done

# %a in --output is the array index. The merge waits with afterany, not afterok: a shard
# whose sweep has a failed configuration exits 1 with its results complete, and they belong in
# the report; afterok would leave the merge pending for ever. compare_merge.sh then names
# every shard that left no results or incomplete ones, and fails.
shards_cmd=(sbatch --parsable --job-name=shadowlab-shards --array="1-$n" --chdir="$PWD"
            --output="$dir/shard-%a.log" "${both[@]}" "${shard_only[@]}" --wrap="$task")
merge_cmd=(sbatch --parsable --job-name=shadowlab-merge --chdir="$PWD"
           --output="$dir/merge.log" "${both[@]}" --wrap="$merge")
if ((dry)); then
    line=""; for w in "${shards_cmd[@]}"; do line+="$(sq "$w") "; done; echo "${line% }"
    line=""; for w in "${merge_cmd[@]:0:3}" --dependency=afterany:JOBID "${merge_cmd[@]:3}"; do
        line+="$(sq "$w") "; done; echo "${line% }"
    exit 0
fi
out=$("${shards_cmd[@]}") || { echo "compare_slurm: sbatch refused the shard array." >&2; exit 1; }
job=${out%%;*}  # --parsable prints "id" or "id;cluster"
[[ $job =~ ^[0-9]+$ ]] || { echo "compare_slurm: sbatch printed '$out', not a job id." >&2; exit 1; }
out=$("${merge_cmd[@]:0:3}" --dependency="afterany:$job" "${merge_cmd[@]:3}") || {
    echo "compare_slurm: sbatch refused the merge job; the shards (job $job) run all the same, and" \
         "scripts/compare_merge.sh --shards $n --dir $dir merges them once they are done." >&2
    exit 1
}
mjob=${out%%;*}
echo "compare_slurm: shards submitted as job $job (array 1-$n), the merge as job $mjob after them."
echo "compare_slurm: follow with: squeue -j $job,$mjob; logs in $dir (shard-K.log, merge.log); report: $dir/report"
