# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_plugin(se2 SOURCES Se2Plugin.cpp OUTPUT_DIRECTORY ${KINOSTEER_BUILD_PLUGIN_DIR})
set_target_properties(kinosteer_system_se2 PROPERTIES INSTALL_RPATH "$ORIGIN/../..;${KINOSTEER_OMPL_RPATH}")
install(TARGETS kinosteer_system_se2 LIBRARY DESTINATION ${KINOSTEER_INSTALL_PLUGIN_DIR})
