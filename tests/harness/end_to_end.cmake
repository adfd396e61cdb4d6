# SPDX-License-Identifier: BSD-3-Clause
# kinosteer_benchmark end to end on a small config.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
endfunction()
function(sql db query expected)
  execute_process(COMMAND sqlite3 "${db}" "${query}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  string(STRIP "${out}" out)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "${expected}")
    message(FATAL_ERROR "${query}: got '${out}', expected '${expected}'")
  endif()
endfunction()

# One full run.
run("${BENCH}" "${CONFIG}" --output "${WORK}/full" --quiet --jobs 2)
foreach(f tiny.log report.html summary.json)
  if(NOT EXISTS "${WORK}/full/${f}")
    message(FATAL_ERROR "missing ${WORK}/full/${f}")
  endif()
endforeach()
run(/usr/bin/ompl_benchmark_statistics "${WORK}/full/tiny.log" -d "${WORK}/full.db")
# rrt and kpiece in both modes (rrt twice in analytical: geometric and steered); prm is
# refused on the asymmetric Dubins space and must not appear.
sql("${WORK}/full.db" "select count(*) from plannerConfigs" "5")
sql("${WORK}/full.db" "select count(*) from plannerConfigs where name like '%PRM%'" "0")
sql("${WORK}/full.db" "select count(*) from runs" "10")
sql("${WORK}/full.db" "select system from experiments" "dubins")
sql("${WORK}/full.db" "select count(*) from runs where solved = 1 and plannerid in (select id from plannerConfigs where name = 'geometric_RRT[analytical]')" "2")
file(READ "${WORK}/full/summary.json" summary)
if(NOT summary MATCHES "\"name\":\"geometric_RRT\\[analytical\\]\",\"mode\":\"analytical\",\"runs\":2,\"solved\":2")
  message(FATAL_ERROR "summary.json lacks the analytical RRT figures:\n${summary}")
endif()

# The same benchmark in two shards merges into the same runs.
run("${BENCH}" "${CONFIG}" --output "${WORK}/shards" --quiet --shard 0/2)
run("${BENCH}" "${CONFIG}" --output "${WORK}/shards" --quiet --shard 1/2)
run(/usr/bin/ompl_benchmark_statistics -a "${WORK}/shards/tiny.shard0of2.log" "${WORK}/shards/tiny.shard1of2.log"
    -d "${WORK}/shards.db")
sql("${WORK}/shards.db" "select count(*) from runs" "10")
execute_process(COMMAND sqlite3 "${WORK}/full.db" "select seed from runs order by seed" OUTPUT_VARIABLE a)
execute_process(COMMAND sqlite3 "${WORK}/shards.db" "select seed from runs order by seed" OUTPUT_VARIABLE b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "shards ran other seeds than the full run:\n${a}\nvs\n${b}")
endif()

# The report renders in headless Chromium.
find_program(CHROMIUM chromium)
if(NOT CHROMIUM)
  message(FATAL_ERROR "chromium is not installed (scripts/debian-packages.txt lists it)")
endif()
execute_process(COMMAND "${CHROMIUM}" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
  --disable-background-networking --disable-component-update --disable-sync --user-data-dir=${WORK}/chromium
  --dump-dom "file://${WORK}/full/report.html" OUTPUT_VARIABLE dom ERROR_VARIABLE chromium_err RESULT_VARIABLE rc TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT dom MATCHES "<svg" OR NOT dom MATCHES "geometric_RRT\\[analytical\\]" OR NOT dom MATCHES "<polyline")
  message(FATAL_ERROR "the report did not render (rc ${rc}):\n${dom}\n${chromium_err}")
endif()
# Every chart section rendered, with tick labels; the machine and the config text are shown.
foreach(id headline accuracy twins convergence solved-by-time planners box-time box-length box-goal-distance
        machine config)
  if(NOT dom MATCHES "id=\"${id}\"")
    message(FATAL_ERROR "the rendered report lacks the element id=\"${id}\":\n${dom}")
  endif()
endforeach()
if(NOT dom MATCHES "<svg[^>]*id=\"convergence\"[^>]*>.*text-anchor=\"middle\">0\\.1</text>"
   OR NOT dom MATCHES "<pre>[^<]*\\[problem\\][^<]*system = dubins" OR NOT dom MATCHES "(log scale)")
  message(FATAL_ERROR "the rendered report lacks log-time tick labels or the config text:\n${dom}")
endif()
string(JSON cores GET "${summary}" machine cores)
string(JSON accuracy LENGTH "${summary}" planners 0 goal_accuracy)
string(JSON twins LENGTH "${summary}" twins)
if(cores LESS 1 OR accuracy LESS 1 OR twins LESS 1)
  message(FATAL_ERROR "summary.json lacks the machine, accuracy or twin figures:\n${summary}")
endif()
