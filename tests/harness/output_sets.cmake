# SPDX-License-Identifier: BSD-3-Clause
# A tool's final write is all or nothing (issue 14): with report.html already a folder where
# the report goes, kinosteer_benchmark, kinosteer_report and kinosteer_report --merge fail
# naming report.html and leave the output folder as it was: no log, sidecar, summary.json,
# saved path or temporary of this run; previous outputs of the same names byte for byte as
# they were; an unrelated file untouched. Once the folder is gone, the same commands succeed.
# A write that fails in a folder the tool created takes the folder away again.
#   -DBENCH=exe -DREPORT=exe -DCONFIG=tiny.cfg -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run rc)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE got OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc STREQUAL "nonzero")
    if(got STREQUAL "0")
      message(FATAL_ERROR "${ARGN}: exit 0, expected a failure\nstdout: ${out}\nstderr: ${err}")
    endif()
  elseif(NOT "${got}" STREQUAL "${rc}")
    message(FATAL_ERROR "${ARGN}: exit ${got}, expected ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

# The folder DIR as a list "name=contents" of its files (recursive), for byte comparison.
function(snapshot dir var)
  file(GLOB_RECURSE files RELATIVE "${dir}" LIST_DIRECTORIES true "${dir}/*")
  list(SORT files)
  set(result)
  foreach(f IN LISTS files)
    if(IS_DIRECTORY "${dir}/${f}")
      list(APPEND result "${f}/")
    else()
      file(READ "${dir}/${f}" hex HEX)
      list(APPEND result "${f}=${hex}")
    endif()
  endforeach()
  set(${var} "${result}" PARENT_SCOPE)
endfunction()

# Fills DIR with an unrelated file, report.html as a non-empty folder, and previous outputs
# NAMES (each holding "previous NAME").
function(prepare dir)
  file(MAKE_DIRECTORY "${dir}/report.html/inside")
  file(WRITE "${dir}/report.html/inside/x.txt" "not a report\n")
  file(WRITE "${dir}/unrelated.txt" "left alone\n")
  foreach(n IN LISTS ARGN)
    file(WRITE "${dir}/${n}" "previous ${n}\n")
  endforeach()
endfunction()

function(expect_unchanged dir before what)
  snapshot("${dir}" after)
  if(NOT after STREQUAL before)
    file(GLOB_RECURSE now RELATIVE "${dir}" LIST_DIRECTORIES true "${dir}/*")
    message(FATAL_ERROR "${what} changed ${dir}; it now holds: ${now}")
  endif()
endfunction()

function(expect_named what)
  set(file report.html)
  if(ARGC GREATER 1)
    set(file "${ARGV1}")
  endif()
  string(REPLACE "." "\\." file_regex "${file}")
  if(NOT err MATCHES "error: cannot replace [^\n]*/${file_regex}: it is a directory")
    message(FATAL_ERROR "${what}: the error does not name ${file}: ${err}")
  endif()
endfunction()

# A config that saves paths, so that the run's set holds .path files too.
file(READ "${CONFIG}" text)
string(REPLACE "seed = 3" "seed = 3\nsave_paths = all" text "${text}")
set(cfg "${WORK}/tiny.cfg")
file(WRITE "${cfg}" "${text}")
set(quick --quiet --run-count 1 --time-limit 0.1)

# kinosteer_benchmark: log, drawing, console, summary.json, report.html and .path files.
set(dir "${WORK}/bench")
prepare("${dir}" tiny.log tiny.paths tiny.console summary.json "tiny_geometric_RRT[analytical]_0.path")
snapshot("${dir}" before)
run(nonzero "${BENCH}" "${cfg}" ${quick} --output "${dir}")
expect_named(kinosteer_benchmark)
expect_unchanged("${dir}" "${before}" kinosteer_benchmark)
file(REMOVE_RECURSE "${dir}/report.html")
run(0 "${BENCH}" "${cfg}" ${quick} --output "${dir}")
file(GLOB saved "${dir}/tiny_*.path")
file(GLOB leftovers "${dir}/*.tmp.*" "${dir}/*.bak.*")
file(READ "${dir}/tiny.log" log)
if(NOT saved OR leftovers OR NOT EXISTS "${dir}/report.html" OR log MATCHES "^previous")
  message(FATAL_ERROR "the run after the folder went did not write its set: paths ${saved}, leftovers ${leftovers}")
endif()

# Two shards of one run, for --merge.
set(shards "${WORK}/shards")
run(0 "${BENCH}" "${cfg}" ${quick} --output "${shards}" --shard 0/2)
run(0 "${BENCH}" "${cfg}" ${quick} --output "${shards}" --shard 1/2)

# A shard's set (log, drawing, console, saved paths; no report): its console a folder.
set(dir "${WORK}/shard")
file(MAKE_DIRECTORY "${dir}/tiny.shard0of2.console")
file(WRITE "${dir}/tiny.shard0of2.log" "previous tiny.shard0of2.log\n")
file(WRITE "${dir}/tiny.shard0of2.paths" "previous tiny.shard0of2.paths\n")
snapshot("${dir}" before)
run(nonzero "${BENCH}" "${cfg}" ${quick} --output "${dir}" --shard 0/2)
expect_named("kinosteer_benchmark --shard" tiny.shard0of2.console)
expect_unchanged("${dir}" "${before}" "kinosteer_benchmark --shard")

# kinosteer_report: summary.json and report.html.
set(dir "${WORK}/report")
prepare("${dir}" summary.json)
file(COPY "${shards}/tiny.shard0of2.log" "${shards}/tiny.shard0of2.paths" DESTINATION "${dir}")
snapshot("${dir}" before)
run(nonzero "${REPORT}" "${dir}/tiny.shard0of2.log")
expect_named(kinosteer_report)
expect_unchanged("${dir}" "${before}" kinosteer_report)
# A comparison of two logs into the same folder.
run(nonzero "${REPORT}" "${dir}/tiny.shard0of2.log" "${shards}/tiny.shard1of2.log" --output "${dir}")
expect_named("kinosteer_report (comparison)")
expect_unchanged("${dir}" "${before}" "kinosteer_report (comparison)")
file(REMOVE_RECURSE "${dir}/report.html")
run(0 "${REPORT}" "${dir}/tiny.shard0of2.log")
file(READ "${dir}/summary.json" summary)
if(summary MATCHES "^previous" OR NOT EXISTS "${dir}/report.html")
  message(FATAL_ERROR "kinosteer_report did not write its set once the folder went")
endif()

# kinosteer_report --merge: the merged log, its drawing, summary.json and report.html.
set(dir "${WORK}/merged")
prepare("${dir}" tiny.log tiny.paths summary.json)
snapshot("${dir}" before)
run(nonzero "${REPORT}" --merge "${shards}/tiny.shard1of2.log" "${shards}/tiny.shard0of2.log" --output "${dir}")
expect_named("kinosteer_report --merge")
expect_unchanged("${dir}" "${before}" "kinosteer_report --merge")
file(REMOVE_RECURSE "${dir}/report.html")
run(0 "${REPORT}" --merge "${shards}/tiny.shard1of2.log" "${shards}/tiny.shard0of2.log" --output "${dir}")
file(READ "${dir}/tiny.log" log)
file(GLOB leftovers "${dir}/*.tmp.*" "${dir}/*.bak.*")
if(log MATCHES "^previous" OR leftovers OR NOT EXISTS "${dir}/report.html")
  message(FATAL_ERROR "kinosteer_report --merge did not write its set once the folder went: leftovers ${leftovers}")
endif()

# A write that fails in a folder the tool created (files limited to 8 KB: the write gets
# EFBIG, SIGXFSZ ignored): the error names the file and the folders made are gone again.
function(run_limited what dir)
  execute_process(COMMAND bash -c "trap '' XFSZ; ulimit -f 8; exec \"$@\"" limited ${ARGN}
                  RESULT_VARIABLE got OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(got STREQUAL "0" OR NOT err MATCHES "error: cannot write ${dir}/[^\n]*: File too large")
    message(FATAL_ERROR "${what} under a file size limit: exit ${got}, stderr: ${err}")
  endif()
  if(EXISTS "${WORK}/new")
    file(GLOB_RECURSE left LIST_DIRECTORIES true "${WORK}/new/*")
    message(FATAL_ERROR "${what} left the folders it created: ${WORK}/new ${left}")
  endif()
endfunction()
run_limited(kinosteer_benchmark "${WORK}/new/a/b" "${BENCH}" "${cfg}" ${quick} --output "${WORK}/new/a/b")
run_limited(kinosteer_report "${WORK}/new/c" "${REPORT}" "${shards}/tiny.shard0of2.log" --output "${WORK}/new/c")
run_limited("kinosteer_report --merge" "${WORK}/new/d" "${REPORT}" --merge "${shards}/tiny.shard0of2.log"
            "${shards}/tiny.shard1of2.log" --output "${WORK}/new/d")
