# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_test(core_Angle_test SOURCES Angle_test.cpp)
kinosteer_add_test(core_FastMath_test SOURCES FastMath_test.cpp)
kinosteer_add_test(core_CarPath_test SOURCES CarPath_test.cpp)
kinosteer_add_test(core_Parse_test SOURCES Parse_test.cpp)
