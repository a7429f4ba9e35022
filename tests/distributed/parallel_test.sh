#!/usr/bin/env bash
# distributed.parallel: a 48-frame turntable rendered as `inkline plan --chunks 4 | parallel
# -j2`, against the same frames rendered in one process; then the same with chunk 2's
# process killed (SIGKILL) midway, and `plan | parallel` run again, which must write only the
# frames missing.
# Usage: parallel_test.sh INKLINE SOURCE_DIR WORKDIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/common.sh"
with_deadline "${BASH_SOURCE[0]}" "$@"

RUN_LIMIT=150  # seconds a run may take (the Debug build renders ~10x slower)
PARALLEL_PID=""

cleanup() {  # a failing test leaves no parallel (nor its inkline jobs) running
  local rc=$?
  if [ -n "$PARALLEL_PID" ] && kill -0 "$PARALLEL_PID" 2>/dev/null; then
    # A first SIGTERM makes GNU parallel start no more jobs; then its jobs are killed, and
    # parallel, still there to reap them, ends; whatever is left after 5 s is killed.
    local p i
    kill -TERM "$PARALLEL_PID" 2>/dev/null || true
    for ((i = 0; i < 50; i++)); do
      for p in $(descendants "$PARALLEL_PID"); do kill -KILL "$p" 2>/dev/null || true; done
      kill -0 "$PARALLEL_PID" 2>/dev/null || break
      sleep 0.1
    done
    kill -KILL "$PARALLEL_PID" 2>/dev/null || true
    wait "$PARALLEL_PID" 2>/dev/null || true
  fi
  return "$rc"
}

descendants() {  # descendants PID: every process below PID, children first
  local c
  for c in $(ps -o pid= --ppid "$1" 2>/dev/null); do
    descendants "$c"
    echo "$c"
  done
}

plan_lines() {  # plan_lines DIR: DIR/plan.txt, one render command per chunk
  mkdir -p "$1"
  (cd "$1" && "$INKLINE" plan "$MESH" "${RENDER_OPTS[@]}" -o 'out/f-####.svg' \
     --chunks "$CHUNKS" --warmup "$FRAMES" > plan.txt) || fail "inkline plan failed"
  [ "$(grep -c . "$1/plan.txt")" -eq "$CHUNKS" ] \
    || fail "inkline plan --chunks $CHUNKS printed $(grep -c . "$1/plan.txt") lines, not $CHUNKS"
}

run_parallel() {  # run_parallel DIR LOG: plan.txt | parallel -j2 in DIR, stdout to DIR/LOG
  (cd "$1" && timeout "$RUN_LIMIT" parallel --will-cite -j2 --joblog "$2.joblog" \
     < plan.txt > "$2" 2> "$2.err") \
    || fail "parallel failed (exit $?): $(tail -n 3 "$1/$2.err" | tr '\n' ' ')"
}

chunk_pid() {  # chunk_pid PID A-B: the inkline process below PID rendering --frames A-B
  local p exe
  for p in $(descendants "$1"); do
    exe="$(readlink "/proc/$p/exe" 2>/dev/null)" || continue
    [ "$exe" = "$INKLINE" ] || continue
    tr '\0' ' ' < "/proc/$p/cmdline" 2>/dev/null | grep -q -- " --frames $2 " && { echo "$p"; return 0; }
  done
  return 1
}

main() {
  common_init "$@"
  command -v parallel >/dev/null \
    || fail "GNU parallel is not installed: apt-get install parallel (./setup.sh test does)"
  parallel --version 2>/dev/null | grep -q "GNU parallel" \
    || fail "'parallel' is not GNU parallel (moreutils' is another): install Debian's parallel"
  trap cleanup EXIT
  build_shim
  render_reference

  # 1. The whole animation, untouched.
  step "inkline plan --chunks $CHUNKS --warmup $FRAMES | parallel -j2"
  local dir="$RUN_DIR/whole" t=$SECONDS
  plan_lines "$dir"
  run_parallel "$dir" run.log
  echo "   done in $((SECONDS - t)) s"
  check_all_frames "$dir/out"
  check_logs "$dir/run.log"

  # 2. Chunk 2's process killed after a few of its frames, then the whole plan run again.
  step "again, paced to one frame per $FRAME_DELAY_MS ms; kill -KILL chunk $KILL_CHUNK after 3 of its frames"
  dir="$RUN_DIR/killed"
  t=$SECONDS
  plan_lines "$dir"
  (export "${PACED_ENV[@]}"; cd "$dir" && exec parallel --will-cite -j2 --joblog first.log.joblog \
     < plan.txt > first.log 2> first.log.err) &
  PARALLEL_PID=$!
  wait_for_frames "$dir/out" "$KILL_FIRST" "$KILL_LAST" 3 "$RUN_LIMIT"
  local victim
  victim="$(chunk_pid "$PARALLEL_PID" "$KILL_FIRST-$KILL_LAST")" \
    || fail "no inkline process rendering --frames $KILL_FIRST-$KILL_LAST under parallel"
  kill -KILL "$victim"
  local rc=0
  wait "$PARALLEL_PID" || rc=$?
  PARALLEL_PID=""
  # GNU parallel's exit status is the number of jobs that failed: the killed one only.
  [ "$rc" -eq 1 ] || fail "parallel exited $rc after one job was killed, expected 1 (one job failed)"
  awk -F'\t' -v f="--frames $KILL_FIRST-$KILL_LAST " 'NR > 1 && index($9, f) && $8 == 9 { n++ } END { exit n == 1 ? 0 : 1 }' \
    "$dir/first.log.joblog" || fail "parallel's joblog does not show chunk $KILL_CHUNK killed by signal 9"
  check_present_complete "$dir/out" "$KILL_FIRST" "$KILL_LAST"
  local span=$((KILL_LAST - KILL_FIRST + 1))
  ((PRESENT_COUNT < span)) \
    || fail "chunk $KILL_CHUNK wrote all $span frames before it was killed (raise FRAME_DELAY_MS)"
  echo "   chunk $KILL_CHUNK killed with $PRESENT_COUNT of its $span frames written, each whole; the other chunks finished"
  LAST_BEFORE_KILL="$(last_present "$dir/out" "$KILL_FIRST" "$KILL_LAST")"
  snapshot "$dir/out" "$RUN_DIR/before-rerun"

  step "inkline plan … | parallel -j2 again: only the missing frames"
  run_parallel "$dir" second.log
  echo "   killed and re-run in $((SECONDS - t)) s"
  check_all_frames "$dir/out" strays-ok
  check_untouched "$dir/out" "$RUN_DIR/before-rerun"
  # The re-run lists exactly the frames that were missing.
  local want got
  want="$(cut -d' ' -f1 "$RUN_DIR/before-rerun" | comm -13 - <(all_frame_names))"
  got="$(grep -oE 'f-[0-9]{4}\.svg$' "$dir/second.log" | sort || true)"
  [ "$want" = "$got" ] \
    || fail "the re-run wrote [$(echo "$got" | oneline)]," \
      "not the missing frames [$(echo "$want" | oneline)]"
  echo "   the re-run wrote the $(echo "$want" | grep -c .) missing frames and no other"
  check_logs --may-miss "$LAST_BEFORE_KILL" "$dir/first.log" "$dir/second.log"

  rm -rf "$RUN_DIR"
  echo "distributed.parallel: passed"
}

main "$@"
