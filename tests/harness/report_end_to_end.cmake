# SPDX-License-Identifier: BSD-3-Clause
# kinosteer_report on the logs of real kinosteer_benchmark runs:
# - the reader round-trips the real logs byte for byte;
# - one log and its sidecar rebuild the benchmark's own report.html and summary.json exactly;
# - a log without its sidecar is reported without the world picture, saying so;
# - two runs compare side by side, summary.json holds both, and the report renders in
#   headless Chromium.
#   -DBENCH=exe -DREPORT=exe -DROUNDTRIP=exe -DCONFIG=tiny.cfg -DFIXTURES=dir -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
  set(ERR "${err}" PARENT_SCOPE)
endfunction()
function(same a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${a}" "${b}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${a} and ${b} differ")
  endif()
endfunction()
function(jq file query expected)
  execute_process(COMMAND jq -r "${query}" "${file}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  string(STRIP "${out}" out)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "${expected}")
    message(FATAL_ERROR "${file}: ${query}: got '${out}', expected '${expected}'")
  endif()
endfunction()

# Two runs of the same config with different seeds, in folders a and b.
run("${BENCH}" "${CONFIG}" --output "${WORK}/a" --quiet --jobs 2)
run("${BENCH}" "${CONFIG}" --output "${WORK}/b" --quiet --jobs 2 --seed 11)
foreach(f a/tiny.log a/tiny.paths b/tiny.log b/tiny.paths)
  if(NOT EXISTS "${WORK}/${f}")
    message(FATAL_ERROR "kinosteer_benchmark wrote no ${WORK}/${f}")
  endif()
endforeach()

# Reader round trip on the real logs and on the checked-in fixtures.
file(GLOB fixtures "${FIXTURES}/*.log")
foreach(log "${WORK}/a/tiny.log" "${WORK}/b/tiny.log" ${fixtures})
  get_filename_component(stem "${log}" NAME_WE)
  run("${ROUNDTRIP}" "${log}" "${WORK}/roundtrip_${stem}.log")
  same("${log}" "${WORK}/roundtrip_${stem}.log")
endforeach()

# One log rebuilds the run's own report, byte for byte.
run("${REPORT}" "${WORK}/a/tiny.log" --output "${WORK}/rebuilt")
same("${WORK}/a/report.html" "${WORK}/rebuilt/report.html")
same("${WORK}/a/summary.json" "${WORK}/rebuilt/summary.json")
# Without --output: into the log's folder.
file(COPY "${WORK}/b/tiny.log" "${WORK}/b/tiny.paths" DESTINATION "${WORK}/inplace")
run("${REPORT}" "${WORK}/inplace/tiny.log")
same("${WORK}/b/summary.json" "${WORK}/inplace/summary.json")

# Without the sidecar: no world picture, and the report and stderr say so.
file(COPY "${WORK}/a/tiny.log" DESTINATION "${WORK}/bare")
run("${REPORT}" "${WORK}/bare/tiny.log" --output "${WORK}/bare/out")
if(NOT ERR MATCHES "No drawing sidecar .*tiny.paths")
  message(FATAL_ERROR "kinosteer_report did not say the sidecar is missing:\n${ERR}")
endif()
file(READ "${WORK}/bare/out/report.html" bare)
if(NOT bare MATCHES "No drawing sidecar" OR bare MATCHES "<polyline fill='none' stroke-width='2'")
  message(FATAL_ERROR "the report without a sidecar should say so and draw no path:\n${bare}")
endif()
jq("${WORK}/bare/out/summary.json" ".planners | length" "5")

# Two logs side by side (same file name: labelled by their folders).
run("${REPORT}" "${WORK}/a/tiny.log" "${WORK}/b/tiny.log" --output "${WORK}/cmp")
set(s "${WORK}/cmp/summary.json")
jq("${s}" "[.logs[].label] | join(\",\")" "a/tiny,b/tiny")
jq("${s}" "[.logs[].seed] | join(\",\")" "3,11")
jq("${s}" "[.logs[].planners | length] | join(\",\")" "5,5")
jq("${s}" ".comparison | length" "5")
jq("${s}" "[.comparison[] | select(.name == \"geometric_RRT[analytical]\") | .logs[] | .runs] | join(\",\")" "2,2")
# The comparison figures are those of each log's own summary.
file(READ "${WORK}/a/summary.json" single)
string(JSON rate GET "${single}" planners 0 success_rate)
string(JSON name GET "${single}" planners 0 name)
jq("${s}" ".comparison[] | select(.name == \"${name}\") | .logs[0].success_rate" "${rate}")
jq("${s}" ".logs[0].planners[0].success_rate" "${rate}")
# Ratios to the first log: 1 for the first log itself, a number or null (no solved run) for the second.
jq("${s}" "[.comparison[] | .logs[0] | select(. != null and .median_time != null) | .time_ratio] | unique | join(\",\")" "1")
jq("${s}" "[.comparison[] | .logs[1] | select(. != null) | has(\"time_ratio\") and has(\"time_beyond_spread\")] | all" "true")
# The config text travels in the log: the rebuilt and compared reports carry it.
jq("${s}" ".logs[1].config_text | test(\"\\\\[problem\\\\]\")" "true")

# The comparison renders in headless Chromium, with both column groups and both worlds.
find_program(CHROMIUM chromium)
if(NOT CHROMIUM)
  message(FATAL_ERROR "chromium is not installed (scripts/debian-packages.txt lists it)")
endif()
execute_process(COMMAND "${CHROMIUM}" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
  --disable-background-networking --disable-component-update --disable-sync --user-data-dir=${WORK}/chromium
  --dump-dom "file://${WORK}/cmp/report.html" OUTPUT_VARIABLE dom ERROR_VARIABLE chromium_err RESULT_VARIABLE rc TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT dom MATCHES "<svg" OR NOT dom MATCHES "colspan=\"4\">a/tiny</th>"
   OR NOT dom MATCHES "colspan=\"6\">b/tiny</th>" OR NOT dom MATCHES "geometric_RRT\\[analytical\\]"
   OR NOT dom MATCHES "<polyline" OR NOT dom MATCHES "<th>time ×</th><th>length ×</th>"
   OR NOT dom MATCHES "id=\"comparison\"" OR NOT dom MATCHES "id=\"box-time\"" OR NOT dom MATCHES "Config text of a/tiny")
  message(FATAL_ERROR "the comparison did not render (rc ${rc}):\n${dom}\n${chromium_err}")
endif()
