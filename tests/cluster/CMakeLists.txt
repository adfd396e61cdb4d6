# SPDX-License-Identifier: BSD-3-Clause
# The README's cluster recipe on real engines: a one-node Slurm cluster (scripts/slurm-local.sh)
# and GNU parallel run a benchmark as 4 shards into one folder; kinosteer_report --merge must
# give the unsharded run's log and report. Label `cluster`; skipped (77) only without root or
# the tools (slurm-wlm, munge, parallel from scripts/debian-packages.txt).
if(TARGET kinosteer_benchmark AND TARGET kinosteer_report)
  add_executable(cluster_compare_runs compare_runs.cpp)
  target_link_libraries(cluster_compare_runs PRIVATE kinosteer_harness)
  target_compile_options(cluster_compare_runs PRIVATE -Wall -Wextra)
  foreach(_engine slurm parallel)
    add_test(NAME cluster_${_engine}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_test.sh ${_engine} $<TARGET_FILE_DIR:kinosteer_benchmark>
        $<TARGET_FILE:cluster_compare_runs> ${PROJECT_SOURCE_DIR}/scripts ${CMAKE_CURRENT_SOURCE_DIR}/cluster.cfg
        ${CMAKE_CURRENT_BINARY_DIR}/${_engine})
    set_tests_properties(cluster_${_engine} PROPERTIES LABELS cluster TIMEOUT 300 SKIP_RETURN_CODE 77
      ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
  endforeach()
endif()
