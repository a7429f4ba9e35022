# shellcheck shell=bash
# What slurm_test.sh and parallel_test.sh share: the arguments, the animation, the sequential
# reference run, the pacing shim, and the checks of a folder of frames. Source it after
# `set -euo pipefail` with the test's three arguments: INKLINE SOURCE_DIR WORKDIR.

export LC_ALL=C  # sort, comm and join agree on one order, whatever the caller's locale

FRAMES=48   # a 48-frame turntable, 1..48
CHUNKS=4    # so chunk 2 (0-based) is frames 25-36
KILL_CHUNK=2
KILL_FIRST=25
KILL_LAST=36
# The render options of every run, sequential or chunked. Dashed: the dash phase is carried
# from frame to frame, so a chunk is byte-identical to the sequential run only when its
# warmup covers every frame before it (--warmup 48 here), which is what the test checks.
RENDER_OPTS=(--fit --turntable 360 --style dashed --size 256x256 --frames "1-$FRAMES")
# A paced run writes one frame per this many ms (slow_rename.c): long enough for the test
# to see a chunk's first frames and kill it before its last, even in the Release build.
FRAME_DELAY_MS=250

# Seconds a test may take: under CTest's TIMEOUT (300), so that its cleanup traps still run.
DEADLINE="${INKLINE_DISTRIBUTED_DEADLINE:-270}"

fail() { echo "FAIL: $*" >&2; exit 1; }
oneline() { tr '\n' ' ' | sed 's/ $//'; }  # a list on one line, for a one-line reason
all_frame_names() { local k; for ((k = 1; k <= FRAMES; k++)); do frame_name "$k"; echo; done; }
step() { echo "-- $*"; }

# with_deadline SCRIPT ARGS...: run the test under `timeout` (once): at DEADLINE it gets
# SIGTERM, whose trap exits through the EXIT trap, which stops the daemons and jobs. CTest's
# own TIMEOUT kills with SIGKILL, which no trap sees: Slurm's daemons would be left running.
with_deadline() {
  [ -n "${INKLINE_TEST_UNDER_DEADLINE:-}" ] && return 0
  # --foreground: the signal goes to the test's shell only, not to its whole process group
  # (Slurm's daemons are in it, and must live until the trap has cancelled the jobs).
  INKLINE_TEST_UNDER_DEADLINE=1 exec timeout --foreground -k 20 "$DEADLINE" bash "$@"
}

common_init() {  # common_init INKLINE SOURCE_DIR WORKDIR: check them, make RUN_DIR
  [ $# -eq 3 ] || fail "usage: $0 INKLINE SOURCE_DIR WORKDIR"
  trap 'echo "FAIL: stopped after $DEADLINE s (or by a signal)" >&2; exit 124' TERM
  trap 'echo "FAIL: interrupted" >&2; exit 130' INT
  INKLINE="$(realpath "$1")"
  SOURCE_DIR="$(realpath "$2")"
  [ -x "$INKLINE" ] || fail "no inkline program at $1"
  MESH="$SOURCE_DIR/samples/meshes/triceratops.off"
  [ -s "$MESH" ] || fail "no $MESH: run samples/fetch-meshes.sh (./setup.sh does)"
  local c
  for c in xmllint cmp stat cc realpath; do
    command -v "$c" >/dev/null || fail "missing $c: install libxml2-utils build-essential (./setup.sh test does)"
  done
  "$INKLINE" plan --help >/dev/null 2>&1 || fail "$INKLINE has no 'plan' command"
  mkdir -p "$3"
  # A folder of this run's own under WORKDIR: two runs at once never share a file.
  RUN_DIR="$(mktemp -d "$(realpath "$3")/run.XXXXXX")"
  echo "work folder: $RUN_DIR"
}

build_shim() {  # the LD_PRELOAD pacing shim, built plain (no sanitizers) for this run
  SHIM="$RUN_DIR/slow_rename.so"
  cc -O2 -shared -fPIC -o "$SHIM" "$SOURCE_DIR/tests/distributed/slow_rename.c" -ldl \
    || fail "cannot build the pacing shim slow_rename.c"
  # An ASan inkline (the Debug build) refuses a library preloaded before its runtime
  # unless told not to check; the check is all it skips.
  PACED_ENV=(LD_PRELOAD="$SHIM" INKLINE_TEST_FRAME_DELAY_MS="$FRAME_DELAY_MS"
             ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0")
}

render_reference() {  # the uninterrupted sequential run every chunked frame must equal
  step "sequential reference: inkline render … --frames 1-$FRAMES in one process"
  local t=$SECONDS
  "$INKLINE" render "$MESH" "${RENDER_OPTS[@]}" -q -o "$RUN_DIR/ref/f-####.svg" \
    || fail "the sequential reference render failed"
  echo "   $FRAMES frames in $((SECONDS - t)) s"
}

frame_name() { printf 'f-%04d.svg' "$1"; }

check_complete() {  # check_complete FILE: a whole SVG (ends with </svg>, parses as XML)
  local f="$1"
  [ -s "$f" ] || fail "$f is empty"
  [ "$(tail -c 16 "$f" | tr -d '[:space:]' | tail -c 6)" = "</svg>" ] \
    || fail "$f does not end with </svg> (cut short?)"
  xmllint --noout "$f" 2>/dev/null || fail "$f is not well-formed XML"
}

check_present_complete() {  # check_present_complete DIR A B: frames A..B of DIR that exist are whole
  local dir="$1" k n=0
  for ((k = $2; k <= $3; k++)); do
    [ -e "$dir/$(frame_name "$k")" ] || continue
    check_complete "$dir/$(frame_name "$k")"
    n=$((n + 1))
  done
  PRESENT_COUNT=$n
}

# check_all_frames DIR [strays-ok]: frames 1..48, each whole and equal to the reference, and
# nothing else in DIR (a finished or SIGTERMed run leaves no temporary file; after a SIGKILL
# the killed process could not remove its own, so "strays-ok" only reports them).
check_all_frames() {
  local dir="$1" strays="${2:-}" k f
  for ((k = 1; k <= FRAMES; k++)); do
    f="$dir/$(frame_name "$k")"
    [ -e "$f" ] || fail "frame $k missing: $f"
    check_complete "$f"
    cmp -s "$f" "$RUN_DIR/ref/$(frame_name "$k")" \
      || fail "frame $k differs from the sequential run: cmp $f $RUN_DIR/ref/$(frame_name "$k")"
  done
  # Nothing but the frames: no temporary file left behind by a finished run.
  local extra
  extra="$(find "$dir" -mindepth 1 ! -name 'f-[0-9][0-9][0-9][0-9].svg' | head -n 5)"
  if [ -n "$extra" ]; then
    [ "$strays" = strays-ok ] || fail "files other than frames in $dir: $(echo "$extra" | tr '\n' ' ')"
    echo "   note: left by the killed process: $(echo "$extra" | tr '\n' ' ')"
  fi
  echo "   frames 1-$FRAMES present, whole (xmllint), byte-equal to the sequential run"
}

snapshot() {  # snapshot DIR FILE: inode and mtime (ns) of every frame in DIR, sorted
  (cd "$1" && find . -maxdepth 1 -name 'f-*.svg' -printf '%f %i %T@\n' | sort) > "$2"
}

check_untouched() {  # check_untouched DIR BEFORE: each frame of BEFORE has its inode and mtime
  local dir="$1" before="$2" now
  now="$(mktemp "$RUN_DIR/snapshot.XXXXXX")"
  snapshot "$dir" "$now"
  local missing
  missing="$(join -v 1 "$before" "$now" | head -n 3)"
  [ -z "$missing" ] || fail "frames there before the re-run are gone: $missing"
  local changed
  changed="$(comm -23 "$before" "$now" | head -n 3)"
  [ -z "$changed" ] \
    || fail "the re-run rewrote frames that were there already (inode/mtime changed): $changed"
  echo "   the $(wc -l < "$before") frames there before the re-run kept their inode and mtime"
}

# check_logs [--may-miss FRAME] LOG...: the paths the logs list (inkline prints each path it
# wrote, one a line). None may be listed twice (a frame written twice), and together they
# must be exactly the frames 1..48: a frame on disk that no log lists was written by a run
# whose output was lost, so inkline must flush each line, or a killed run's log misses what
# it wrote. --may-miss: the last frame a SIGKILLed run wrote may be unlisted, and only it (the
# kill may land between its rename and the print of its path: no program can close that; a
# SIGTERM waits until the path is printed).
check_logs() {
  local may_miss=""
  if [ "${1:-}" = --may-miss ]; then may_miss="$2"; shift 2; fi
  local lists
  lists="$(mktemp "$RUN_DIR/written.XXXXXX")"
  cat "$@" | grep -E 'f-[0-9]{4}\.svg$' | sed -E 's#.*(f-[0-9]{4}\.svg)$#\1#' | sort > "$lists" || true
  local twice
  twice="$(uniq -d "$lists" | head -n 5 | oneline)"
  [ -z "$twice" ] || fail "frames written twice (listed in two logs, or twice in one): $twice"
  local expected
  expected="$(mktemp "$RUN_DIR/expected.XXXXXX")"
  all_frame_names > "$expected"
  local unlisted
  unlisted="$(comm -23 "$expected" "$lists" | head -n 12 | oneline)"
  if [ -n "$may_miss" ] && [ "$unlisted" = "$may_miss" ]; then
    echo "   note: $may_miss, the killed run's last frame, is in no log (killed before it printed the path)"
    unlisted=""
  fi
  [ -z "$unlisted" ] || fail "frames on disk that no log lists: $unlisted (inkline must flush" \
    "stdout after each path: a killed run loses unflushed lines)"
  echo "   the logs list each of the $FRAMES frames once: none written twice"
}

last_present() {  # last_present DIR A B: the highest frame of A..B in DIR, by name
  local k
  for ((k = $3; k >= $2; k--)); do
    [ -e "$1/$(frame_name "$k")" ] && { frame_name "$k"; return 0; }
  done
  return 1
}

wait_for_frames() {  # wait_for_frames DIR A B N SECONDS: until N of frames A..B exist
  local dir="$1" a="$2" b="$3" want="$4" limit="$5" start=$SECONDS k n
  while :; do
    n=0
    for ((k = a; k <= b; k++)); do [ -e "$dir/$(frame_name "$k")" ] && n=$((n + 1)); done
    ((n >= want)) && { SEEN_COUNT=$n; return 0; }
    ((SECONDS - start <= limit)) || fail "after $limit s only $n of frames $a-$b were written"
    sleep 0.05
  done
}
