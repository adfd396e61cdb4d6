# SPDX-License-Identifier: BSD-3-Clause
kinosteer_add_test(ompl_CarStateSpaces_test SOURCES CarStateSpaces_test.cpp TIMEOUT 900)
# Replaces operator new: not meaningful under AddressSanitizer, which owns the allocator.
if(NOT KINOSTEER_SANITIZE)
  kinosteer_add_test(ompl_NoAllocation_test SOURCES NoAllocation_test.cpp)
endif()
kinosteer_add_test(ompl_ValidSegmentCount_test SOURCES ValidSegmentCount_test.cpp)
kinosteer_add_test(ompl_FootprintMotionValidator_test SOURCES FootprintMotionValidator_test.cpp)
kinosteer_add_test(ompl_InformedSampling_test SOURCES InformedSampling_test.cpp)
kinosteer_add_test(ompl_DropInRrtStar_test SOURCES DropInRrtStar_test.cpp TIMEOUT 600)
kinosteer_add_test(ompl_OmplDefects_test SOURCES OmplDefects_test.cpp)
kinosteer_add_test(ompl_SteeringNearestNeighbors_test SOURCES SteeringNearestNeighbors_test.cpp)
kinosteer_add_test(ompl_DistanceMemo_test SOURCES DistanceMemo_test.cpp)
