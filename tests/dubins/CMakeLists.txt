# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_test(dubins_DubinsSteering_test SOURCES DubinsSteering_test.cpp)
if(KINOSTEER_LONG_TESTS)
  # 100× the cases: 1.2·10⁷ random and 2.4·10⁶ structured pairs.
  add_test(NAME dubins_DubinsSteering_long COMMAND dubins_DubinsSteering_test)
  set_tests_properties(dubins_DubinsSteering_long PROPERTIES TIMEOUT 7200 LABELS long
    ENVIRONMENT "KINOSTEER_TEST_SCALE=100")
endif()
kinosteer_add_test(dubins_DubinsFastSelection_test SOURCES DubinsFastSelection_test.cpp)
kinosteer_add_test(dubins_SymmetricDubins_test SOURCES SymmetricDubins_test.cpp)
