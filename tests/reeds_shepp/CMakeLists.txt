# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_test(reeds_shepp_ReedsSheppSteering_test SOURCES ReedsSheppSteering_test.cpp)
if(KINOSTEER_LONG_TESTS)
  add_test(NAME reeds_shepp_ReedsSheppSteering_long COMMAND reeds_shepp_ReedsSheppSteering_test)
  set_tests_properties(reeds_shepp_ReedsSheppSteering_long PROPERTIES TIMEOUT 7200 LABELS long
    ENVIRONMENT "KINOSTEER_TEST_SCALE=100")
endif()
kinosteer_add_test(reeds_shepp_ReedsSheppFastSelection_test SOURCES ReedsSheppFastSelection_test.cpp)
