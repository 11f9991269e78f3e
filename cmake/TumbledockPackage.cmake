# The installable package: `cmake --install build --prefix <p>`, then find_package(tumbledock
# CONFIG) with CMAKE_PREFIX_PATH=<p> gives tumbledock::<library> for every library made by
# tumbledock_add_library (cmake/TumbledockHelpers.cmake registers them), tumbledock::lapacke,
# tumbledock::random123, tumbledock::openturns and the tumbledock::tumbledock executable. The
# libraries are static, so the package config finds every package they link, PUBLIC or PRIVATE. Included at the end of
# the top-level CMakeLists.txt, after every library and the executable exist.
include(CMakePackageConfigHelpers)
set(TUMBLEDOCK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/tumbledock)

tumbledock_install_library(tumbledock_lapacke lapacke)
tumbledock_install_library(tumbledock_random123 random123)
tumbledock_install_library(tumbledock_openturns openturns)
install(TARGETS tumbledock EXPORT tumbledockTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT tumbledockTargets NAMESPACE tumbledock:: DESTINATION ${TUMBLEDOCK_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tumbledockConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/tumbledockConfig.cmake
  INSTALL_DESTINATION ${TUMBLEDOCK_INSTALL_CMAKEDIR}
  PATH_VARS TUMBLEDOCK_INSTALL_INCLUDEDIR)
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/tumbledockConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/package/tumbledockConfig.cmake
  ${PROJECT_BINARY_DIR}/package/tumbledockConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/FindLAPACKE.cmake
  ${CMAKE_CURRENT_LIST_DIR}/FindRandom123.cmake
  DESTINATION ${TUMBLEDOCK_INSTALL_CMAKEDIR})
