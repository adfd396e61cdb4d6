kinosteer_add_plugin(dubins SOURCES DubinsPlugin.cpp OUTPUT_DIRECTORY ${KINOSTEER_BUILD_PLUGIN_DIR})
install(TARGETS kinosteer_system_dubins LIBRARY DESTINATION ${KINOSTEER_INSTALL_PLUGIN_DIR})
