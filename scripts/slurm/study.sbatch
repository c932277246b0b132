#!/bin/bash
# A tweezers study on Slurm: one job-array task per shard, each pipeline on its own DDS
# domain, then a merge step into the report of one unsharded run.
#
#   scripts/slurm/study.sbatch submit STUDY_FILE OUT_DIR SHARDS [tweezers-study options...]
#       submits the array (SHARDS tasks) and the merge job (afterok); prints both job ids.
#   sbatch --array=0-3 scripts/slurm/study.sbatch shard STUDY_FILE OUT_DIR [options...]
#   sbatch scripts/slurm/study.sbatch merge OUT_DIR SHARDS
#       what `submit` runs (a task of the array; the merge).
#
# From the repository root (the jobs run in the submit directory). Environment:
#   TWEEZERS_BIN_DIR         the binaries (default: build/bin)
#   TWEEZERS_STUDY_DOMAIN    first DDS domain; task I uses DOMAIN + I (default 20)
#SBATCH --job-name=tweezers-study
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%x-%A_%a.log
set -euo pipefail

bin=${TWEEZERS_BIN_DIR:-build/bin}
[[ $bin = /* ]] || bin="${SLURM_SUBMIT_DIR:-$PWD}/$bin"
mode=${1:-}
shift || true

usage() {
  sed -n '2,15p' "$0" >&2
  exit 2
}

case "$mode" in
  submit)
    [[ $# -ge 3 ]] || usage
    study=$1 out=$2 shards=$3
    shift 3
    [[ $shards =~ ^[0-9]+$ && $shards -ge 1 ]] || { echo "SHARDS must be >= 1" >&2; exit 2; }
    mkdir -p "$out"
    array=$(sbatch --parsable --array=0-$((shards - 1)) --output="$out/slurm-shard-%a.log" \
      --export=ALL "$0" shard "$study" "$out" "$@")
    merge=$(sbatch --parsable --dependency=afterok:"${array%%;*}" \
      --output="$out/slurm-merge.log" --export=ALL "$0" merge "$out" "$shards")
    echo "array ${array%%;*} merge ${merge%%;*}"
    ;;
  shard)
    [[ $# -ge 2 ]] || usage
    study=$1 out=$2
    shift 2
    task=${SLURM_ARRAY_TASK_ID:?shard runs as a task of a job array (sbatch --array)}
    count=${SLURM_ARRAY_TASK_COUNT:?}
    domain=$(( ${TWEEZERS_STUDY_DOMAIN:-20} + task ))
    (( domain <= 232 )) || { echo "DDS domain $domain > 232: fewer shards or a lower TWEEZERS_STUDY_DOMAIN" >&2; exit 2; }
    exec "$bin/tweezers-study" run "$study" --shard "$task/$count" --domain "$domain" \
      --out "$out/shard-$task" "$@"
    ;;
  merge)
    [[ $# -eq 2 ]] || usage
    out=$1 shards=$2
    reports=()
    for ((i = 0; i < shards; ++i)); do reports+=("$out/shard-$i/report.json"); done
    exec "$bin/tweezers-study" merge "${reports[@]}" --out "$out/merged"
    ;;
  *)
    usage
    ;;
esac
