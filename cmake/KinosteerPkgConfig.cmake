# SPDX-License-Identifier: BSD-3-Clause
# pkg-config files, one a component (kinosteer-<component>.pc) and kinosteer.pc for all:
#   pkg-config --cflags --libs kinosteer-ompl
set(_kinosteer_pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
# The .pc files find the prefix relative to themselves, so an installed tree can move.
file(RELATIVE_PATH KINOSTEER_PC_UP "/root/${_kinosteer_pc_dir}" "/root")
# component  requires (pkg-config names)      private requires      libraries
set(_kinosteer_pc_analysis_requires "eigen3")
set(_kinosteer_pc_analysis_libs "-lkinosteer_analysis")
set(_kinosteer_pc_steering_requires "eigen3 kinosteer-analysis")
set(_kinosteer_pc_steering_libs "-lkinosteer_steering")
set(_kinosteer_pc_ompl_requires "kinosteer-steering ompl")
set(_kinosteer_pc_ompl_libs "-lkinosteer_ompl")
set(_kinosteer_pc_collision_requires "kinosteer-ompl")
set(_kinosteer_pc_collision_private "fcl assimp")
set(_kinosteer_pc_collision_libs "-lkinosteer_collision")
set(_kinosteer_pc_plugin_requires "kinosteer-collision")
set(_kinosteer_pc_plugin_libs "")
foreach(_c analysis steering ompl collision plugin)
  set(KINOSTEER_PC_NAME "kinosteer-${_c}")
  set(KINOSTEER_PC_DESCRIPTION "Kinosteer ${_c} component")
  set(KINOSTEER_PC_REQUIRES "${_kinosteer_pc_${_c}_requires}")
  set(KINOSTEER_PC_REQUIRES_PRIVATE "${_kinosteer_pc_${_c}_private}")
  set(KINOSTEER_PC_LIBS "${_kinosteer_pc_${_c}_libs}")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/kinosteer.pc.in"
                 "${PROJECT_BINARY_DIR}/pkgconfig/kinosteer-${_c}.pc" @ONLY)
endforeach()
set(KINOSTEER_PC_NAME "kinosteer")
set(KINOSTEER_PC_DESCRIPTION "Kinosteer, every component")
set(KINOSTEER_PC_REQUIRES "kinosteer-analysis kinosteer-steering kinosteer-ompl kinosteer-collision")
set(KINOSTEER_PC_REQUIRES_PRIVATE "")
set(KINOSTEER_PC_LIBS "")
configure_file("${PROJECT_SOURCE_DIR}/cmake/kinosteer.pc.in" "${PROJECT_BINARY_DIR}/pkgconfig/kinosteer.pc" @ONLY)
install(DIRECTORY "${PROJECT_BINARY_DIR}/pkgconfig/" DESTINATION "${_kinosteer_pc_dir}")
