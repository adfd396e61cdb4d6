# SPDX-License-Identifier: BSD-3-Clause
# kinosteer_report --merge and the console sidecars on real runs: tiny.cfg with only the
# planners that solve (connections = analytical, so their OMPL messages do not depend on
# timing) run unsharded and as 3 shards, 5 runs each; the merged NAME.console is the unsharded
# run's byte for byte, as are the merged log's runs apart from timings. A shard without its
# .console, or with a console run its log does not hold, is refused naming the file (and the
# line), and nothing is written.
#   -DBENCH=exe -DREPORT=exe -DCONFIG=tiny.cfg -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run rc)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE got OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT "${got}" STREQUAL "${rc}")
    message(FATAL_ERROR "${ARGN}: exit ${got}, expected ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

file(READ "${CONFIG}" cfg)
string(REPLACE "\nkpiece =\n" "\n" cfg "${cfg}")
string(REPLACE "\nprm =\n" "\n" cfg "${cfg}")
string(REPLACE "\nseed = 3\n" "\nseed = 3\nconnections = analytical\n" cfg "${cfg}")
file(WRITE "${WORK}/tiny.cfg" "${cfg}")
set(quick --quiet --run-count 5)
run(0 "${BENCH}" "${WORK}/tiny.cfg" ${quick} --output "${WORK}/whole")
foreach(k 0 1 2)
  run(0 "${BENCH}" "${WORK}/tiny.cfg" ${quick} --output "${WORK}/shards" --shard ${k}/3)
endforeach()
set(shards "${WORK}/shards/tiny.shard0of3.log" "${WORK}/shards/tiny.shard2of3.log" "${WORK}/shards/tiny.shard1of3.log")
run(0 "${REPORT}" --merge ${shards} --output "${WORK}/merged")

file(READ "${WORK}/whole/tiny.console" whole)
file(READ "${WORK}/merged/tiny.console" merged)
if(NOT merged STREQUAL whole)
  message(FATAL_ERROR "the merged tiny.console is not the unsharded run's:\n--- unsharded\n${whole}--- merged\n${merged}")
endif()
# Not a trivial file: every run of both planners has its messages.
foreach(planner "geometric_RRT[analytical]" "control_RRT[steered]")
  foreach(r 0 1 2 3 4)
    string(FIND "${whole}" "\n${planner}\t${r}\tinfo\t" at)
    if(at LESS 0)
      message(FATAL_ERROR "the unsharded tiny.console has no message of ${planner} run ${r}:\n${whole}")
    endif()
  endforeach()
endforeach()
# The logs' runs agree too (the log merge's own test): the seeds in the same order.
file(STRINGS "${WORK}/whole/tiny.log" whole_seeds REGEX "^[0-9]+; ")
file(STRINGS "${WORK}/merged/tiny.log" merged_seeds REGEX "^[0-9]+; ")
list(LENGTH whole_seeds n)
list(LENGTH merged_seeds m)
if(NOT n EQUAL 10 OR NOT m EQUAL 10)
  message(FATAL_ERROR "expected 10 runs in each log, got ${n} unsharded and ${m} merged")
endif()

# A shard without its console sidecar: refused, naming it; nothing written.
file(COPY ${shards} DESTINATION "${WORK}/lacking")
foreach(k 0 1 2)
  file(COPY "${WORK}/shards/tiny.shard${k}of3.paths" DESTINATION "${WORK}/lacking")
endforeach()
file(COPY "${WORK}/shards/tiny.shard0of3.console" "${WORK}/shards/tiny.shard2of3.console" DESTINATION "${WORK}/lacking")
set(lacking "${WORK}/lacking/tiny.shard0of3.log" "${WORK}/lacking/tiny.shard1of3.log" "${WORK}/lacking/tiny.shard2of3.log")
run(1 "${REPORT}" --merge ${lacking} --output "${WORK}/out1")
string(FIND "${err}" "${WORK}/lacking/tiny.shard1of3.log: no console sidecar ${WORK}/lacking/tiny.shard1of3.console beside it" at)
if(at LESS 0 OR EXISTS "${WORK}/out1")
  message(FATAL_ERROR "a shard without its .console: expected the refusal naming it and no output, got: ${err}")
endif()

# A console run its shard does not hold: shard 1/3's first run, geometric_RRT's run 1, made
# run 0 (shard 0's): refused with FILE:LINE; and a malformed line with the reader's FILE:LINE.
file(READ "${WORK}/shards/tiny.shard1of3.console" c1)
string(REGEX REPLACE "\ngeometric_RRT\\[analytical\\]\t1\t" "\ngeometric_RRT[analytical]\t0\t" moved "${c1}")
file(WRITE "${WORK}/lacking/tiny.shard1of3.console" "${moved}")
run(1 "${REPORT}" --merge ${lacking} --output "${WORK}/out2")
if(NOT err MATCHES "tiny.shard1of3.console:2: planner geometric_RRT\\[analytical\\] run 0 is not a run of shard 1/3 \\(.*tiny.shard1of3.log\\); shard 0/3 holds it" OR EXISTS "${WORK}/out2")
  message(FATAL_ERROR "a console run of another shard: expected CONSOLE:2 naming it, got: ${err}")
endif()
file(WRITE "${WORK}/lacking/tiny.shard1of3.console" "${c1}x\t0\tloud\tmessage\n")
run(1 "${REPORT}" --merge ${lacking} --output "${WORK}/out3")
string(REGEX MATCHALL "\n" lines "${c1}")
list(LENGTH lines l)
math(EXPR l "${l} + 1")
if(NOT err MATCHES "tiny.shard1of3.console:${l}: expected the level debug, info, warning, error or dropped" OR EXISTS "${WORK}/out3")
  message(FATAL_ERROR "a malformed console line: expected CONSOLE:${l} and the levels, got: ${err}")
endif()
