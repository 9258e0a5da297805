# ppfc::controller: the paper's PPFC, free of any simulator.
add_library(ppfc_controller
  src/robot_model.cpp
  src/path.cpp
  src/ocp.cpp
  src/qp_solver.cpp
  src/qp_active_set.cpp
  src/sqp_solver.cpp
  src/sqp_realtime.cpp
  src/joint_command.cpp
  src/external_controller.cpp
  src/path_following_controller.cpp
  src/approach_controller.cpp
  src/clik_controller.cpp
)
add_library(ppfc::controller ALIAS ppfc_controller)
set_target_properties(ppfc_controller PROPERTIES EXPORT_NAME controller)
target_include_directories(ppfc_controller PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# ppfc_warnings only while building here: it is not part of the installed package
target_link_libraries(ppfc_controller
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model $<BUILD_INTERFACE:ppfc_warnings>)
target_compile_features(ppfc_controller PUBLIC cxx_std_17)

# installed: the library, its headers and the CMake package <prefix>/lib/cmake/ppfc, so that
# find_package(ppfc) gives ppfc::controller (examples/drive_controller builds against it)
include(CMakePackageConfigHelpers)
set(ppfc_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ppfc)
install(TARGETS ppfc_controller EXPORT ppfcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ppfc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ppfcTargets NAMESPACE ppfc:: DESTINATION ${ppfc_package_dir})
configure_package_config_file(cmake/ppfcConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ppfcConfig.cmake INSTALL_DESTINATION ${ppfc_package_dir})
# 0.x: a new minor version may change the API
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ppfcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ppfcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ppfcConfigVersion.cmake
        DESTINATION ${ppfc_package_dir})
