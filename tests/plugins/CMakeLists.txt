# The contract every system plugin must keep, checked on each built plugin through the
# harness's loader: analytical traversals follow interpolate() and respect their speed
# bounds; control traversals follow propagate() and respect theirs.
kinosteer_add_test(plugins_Contract_test SOURCES PluginContract_test.cpp TIMEOUT 900)
add_dependencies(plugins_Contract_test kinosteer_plugins)
set_tests_properties(plugins_Contract_test PROPERTIES
  ENVIRONMENT "KINOSTEER_PLUGIN_PATH=${KINOSTEER_BUILD_PLUGIN_DIR}")
