# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_plugin(reeds_shepp SOURCES ReedsSheppPlugin.cpp OUTPUT_DIRECTORY ${KINOSTEER_BUILD_PLUGIN_DIR})
set_target_properties(kinosteer_system_reeds_shepp PROPERTIES INSTALL_RPATH "$ORIGIN/../..;${KINOSTEER_OMPL_RPATH}")
install(TARGETS kinosteer_system_reeds_shepp LIBRARY DESTINATION ${KINOSTEER_INSTALL_PLUGIN_DIR})
