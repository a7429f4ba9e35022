#!/usr/bin/env bash
# distributed.slurm: a 48-frame turntable rendered as a Slurm array job written by
# `inkline plan --slurm`, on a private single-node Slurm (slurm_local.sh), against the same
# frames rendered in one process; then the same job with chunk 2's task cancelled midway and
# resubmitted alone, which must complete the animation without rewriting a frame.
# Usage: slurm_test.sh INKLINE SOURCE_DIR WORKDIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/common.sh"
with_deadline "${BASH_SOURCE[0]}" "$@"
source "$here/slurm_local.sh"

JOB_LIMIT=150  # seconds a job may take (the Debug build renders ~10x slower)

plan_job() {  # plan_job DIR: job.sh in DIR, the animation in 4 chunks, warmup covering all
  mkdir -p "$1"
  (cd "$1" && "$INKLINE" plan "$MESH" "${RENDER_OPTS[@]}" -o 'out/f-####.svg' \
     --chunks "$CHUNKS" --warmup "$FRAMES" --slurm job.sh >/dev/null) \
    || fail "inkline plan --slurm failed"
  [ -s "$1/job.sh" ] || fail "inkline plan --slurm wrote no $1/job.sh"
  grep -q "^#SBATCH --array=0-$((CHUNKS - 1))\$" "$1/job.sh" \
    || fail "job.sh has no '#SBATCH --array=0-$((CHUNKS - 1))' line"
}

submit() {  # submit DIR [sbatch options]: sets JOB to the new job's id
  local dir="$1" out
  shift
  out="$(cd "$dir" && sbatch --parsable "$@" job.sh)" || fail "sbatch $* job.sh failed"
  JOB="${out%%;*}"
  [[ "$JOB" =~ ^[0-9]+$ ]] || fail "sbatch printed no job id: $out"
}

# task_states JOB: "TASK STATE" per array task, as slurmctld still knows it (MinJobAge);
# COMPLETED is an exit status of 0 (FAILED otherwise), CANCELLED whatever the status was.
task_states() {
  scontrol -o show job "$1" | sed -nE 's/.*ArrayTaskId=([0-9]+) .*JobState=([A-Z_]+) .*/\1 \2/p' | sort -n
}

check_states() {  # check_states JOB "0 COMPLETED"...: each task ended as expected
  local job="$1" got want
  shift
  got="$(task_states "$job")"
  want="$(printf '%s\n' "$@")"
  [ "$got" = "$want" ] || fail "job $job's tasks ended as [$(echo "$got" | oneline)]," \
    "not [$(echo "$want" | oneline)] (logs: $(task_logs | oneline))"
}

task_logs() {  # the per-task stdout files: inkline-JOB_TASK.log (Slurm's default: slurm-*.out)
  ls "$DIR"/*.log "$DIR"/*.out 2>/dev/null || true
}

main() {
  common_init "$@"
  build_shim
  render_reference

  step "start a private single-node Slurm"
  local t=$SECONDS
  SLURM_LOCAL_SAVE_LOGS="$RUN_DIR/slurm-logs"
  slurm_start
  echo "   up in $((SECONDS - t)) s: $(sinfo -h -o '%P %T %D node(s), %c CPUs')"

  # 1. The whole job, untouched.
  step "inkline plan --chunks $CHUNKS --warmup $FRAMES --slurm job.sh; sbatch job.sh; wait"
  DIR="$RUN_DIR/whole"
  plan_job "$DIR"
  t=$SECONDS
  submit "$DIR"
  slurm_wait_job "$JOB" "$JOB_LIMIT" || fail "job $JOB did not finish in $JOB_LIMIT s"
  echo "   job $JOB done in $((SECONDS - t)) s"
  check_states "$JOB" "0 COMPLETED" "1 COMPLETED" "2 COMPLETED" "3 COMPLETED"
  check_all_frames "$DIR/out"
  local logs
  logs="$(task_logs)"
  [ "$(echo "$logs" | grep -c .)" -eq "$CHUNKS" ] \
    || fail "expected one stdout log per task ($CHUNKS), found: $(echo "$logs" | oneline)" \
      "(job.sh needs #SBATCH --output=...%A_%a...)"
  # shellcheck disable=SC2086
  check_logs $logs

  # 2. Chunk 2's task cancelled after a few of its frames, then resubmitted alone.
  step "again, paced to one frame per $FRAME_DELAY_MS ms; scancel task $KILL_CHUNK after 3 of its frames"
  DIR="$RUN_DIR/killed"
  plan_job "$DIR"
  t=$SECONDS
  JOB=""
  (export "${PACED_ENV[@]}"; cd "$DIR" && sbatch --parsable job.sh) > "$RUN_DIR/killed.jobid" \
    || fail "sbatch job.sh failed"
  JOB="$(cut -d';' -f1 < "$RUN_DIR/killed.jobid")"
  wait_for_frames "$DIR/out" "$KILL_FIRST" "$KILL_LAST" 3 "$JOB_LIMIT"
  scancel "${JOB}_${KILL_CHUNK}" || fail "scancel ${JOB}_${KILL_CHUNK} failed"
  slurm_wait_job "$JOB" "$JOB_LIMIT" || fail "job $JOB did not finish in $JOB_LIMIT s"
  check_states "$JOB" "0 COMPLETED" "1 COMPLETED" "$KILL_CHUNK CANCELLED" "3 COMPLETED"
  check_present_complete "$DIR/out" "$KILL_FIRST" "$KILL_LAST"
  local span=$((KILL_LAST - KILL_FIRST + 1))
  ((PRESENT_COUNT < span)) \
    || fail "task $KILL_CHUNK wrote all $span frames before scancel took effect (raise FRAME_DELAY_MS)"
  echo "   task $KILL_CHUNK cancelled with $PRESENT_COUNT of its $span frames written, each whole"
  snapshot "$DIR/out" "$RUN_DIR/before-resubmit"

  step "sbatch --array=$KILL_CHUNK job.sh: the task again, alone"
  submit "$DIR" --array="$KILL_CHUNK"
  slurm_wait_job "$JOB" "$JOB_LIMIT" || fail "job $JOB did not finish in $JOB_LIMIT s"
  check_states "$JOB" "$KILL_CHUNK COMPLETED"
  echo "   killed and resubmitted in $((SECONDS - t)) s"
  check_all_frames "$DIR/out"
  check_untouched "$DIR/out" "$RUN_DIR/before-resubmit"
  logs="$(task_logs)"
  [ "$(echo "$logs" | grep -c .)" -eq $((CHUNKS + 1)) ] \
    || fail "expected $((CHUNKS + 1)) task logs ($CHUNKS + the resubmitted one), found: $(echo "$logs" | oneline)"
  # scancel's SIGTERM waits until the frame being committed is renamed and its path printed
  # (OutputFiles::commit): every frame written is in a log, also the killed task's last.
  # shellcheck disable=SC2086
  check_logs $logs

  rm -rf "$RUN_DIR"
  echo "distributed.slurm: passed"
}

main "$@"
