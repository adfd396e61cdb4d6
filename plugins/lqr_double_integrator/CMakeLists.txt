# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_plugin(lqr_double_integrator SOURCES LqrDoubleIntegratorPlugin.cpp OUTPUT_DIRECTORY ${KINOSTEER_BUILD_PLUGIN_DIR})
set_target_properties(kinosteer_system_lqr_double_integrator PROPERTIES INSTALL_RPATH "$ORIGIN/../..;${KINOSTEER_OMPL_RPATH}")
install(TARGETS kinosteer_system_lqr_double_integrator LIBRARY DESTINATION ${KINOSTEER_INSTALL_PLUGIN_DIR})
