# tests for src/riccati
# SLICOT oracle + SDRE-shaped instance generator, shared by the tests and bench/riccati_bench.
add_library(tumbledock_riccati_test_support STATIC slicot_oracle.cpp)
target_include_directories(tumbledock_riccati_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tumbledock_riccati_test_support
  PUBLIC Eigen3::Eigen tumbledock_test_eigen_oracles
  PRIVATE ${SLICOT_LIBRARY} LAPACK::LAPACK BLAS::BLAS gfortran)
tumbledock_target_defaults(tumbledock_riccati_test_support)

# The CARE checks of care_checks.h, instantiated once for the sizes the tests use (two sources,
# so that they compile side by side).
tumbledock_add_test(riccati_care_checks
  SOURCES care_checks.cpp care_checks_sdre.cpp
  DEPS tumbledock::riccati tumbledock_riccati_test_support)
tumbledock_add_test(riccati_care_test
  SOURCES care_test.cpp
  DEPS tumbledock::riccati tumbledock_riccati_test_support)
tumbledock_add_test(riccati_care_slicot_test
  SOURCES care_slicot_test.cpp
  DEPS tumbledock::riccati tumbledock_riccati_test_support)
tumbledock_add_test(riccati_care_kernels_test
  SOURCES care_kernels_test.cpp
  DEPS tumbledock::riccati tumbledock_riccati_test_support)
tumbledock_add_test(riccati_care_warm_start_test
  SOURCES care_warm_start_test.cpp
  DEPS tumbledock::riccati tumbledock_riccati_test_support)
tumbledock_add_test(riccati_hurwitz_certificate_test
  SOURCES hurwitz_certificate_test.cpp
  DEPS tumbledock::riccati tumbledock_riccati_test_support)
