# The distributed-rendering tests: `inkline plan` chunks run by a real single-node Slurm
# (slurm_local.sh starts a private one) and by GNU parallel, each frame checked against the
# same animation rendered in one process, and a chunk killed midway and run again.
# They need slurm-wlm, munge, parallel, libxml2-utils, iproute2 and procps (setup.sh's
# TEST_PACKAGES): without them they fail and say what to install, they never skip. Each
# script stops itself (and its daemons) after 270 s, before CTest's TIMEOUT would kill it
# without running its cleanup.
foreach(kind slurm parallel)
  add_test(NAME distributed.${kind}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${kind}_test.sh $<TARGET_FILE:inkline>
            ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${kind}-work)
  # One lock for both: each wants the two cores to itself (its timing-based kill case), and
  # parallel_test's -j2 would slow the Slurm tasks down.
  set_tests_properties(distributed.${kind} PROPERTIES
    RESOURCE_LOCK inkline_distributed
    TIMEOUT 300)
endforeach()
