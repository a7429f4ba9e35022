/* A test shim, preloaded (LD_PRELOAD) into inkline by the distributed tests: after each
 * rename() onto a file whose name ends in ".svg" it sleeps INKLINE_TEST_FRAME_DELAY_MS
 * milliseconds. inkline writes each frame to a temporary file and renames it into place,
 * so this paces a render to one frame per delay without changing a byte of its output:
 * a chunk that would take 50 ms then runs long enough for the test to kill it midway.
 * Before, not after: a kill then lands while the next frame waits, not in the gap between
 * a frame's rename and inkline printing its path (which a log check would see as unlisted).
 * Built by the test scripts with the system's cc (plain, not sanitized: an ASan binary
 * then runs with ASAN_OPTIONS=verify_asan_link_order=0). Nothing else is touched: other
 * renames, and every rename without the variable, go straight through. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int (*real_rename)(const char*, const char*);

int rename(const char* from, const char* to) {
  if (!real_rename) real_rename = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
  if (!real_rename) { errno = ENOSYS; return -1; }
  const char* ms = getenv("INKLINE_TEST_FRAME_DELAY_MS");
  const size_t n = to ? strlen(to) : 0;
  if (ms && n > 4 && strcmp(to + n - 4, ".svg") == 0) {
    const long d = strtol(ms, NULL, 10);
    struct timespec t = {d / 1000, (d % 1000) * 1000000L};
    while (d > 0 && nanosleep(&t, &t) != 0 && errno == EINTR) {}
  }
  return real_rename(from, to);
}
