# boundary: root finder and surface fits on problems with known answers; the boundary study on
# the real model (small and fast).
tumbledock_add_test(boundary_root_finder_test SOURCES root_finder_test.cpp DEPS tumbledock::boundary)
tumbledock_add_test(boundary_surface_fit_test SOURCES surface_fit_test.cpp DEPS tumbledock::boundary)
tumbledock_add_test(boundary_study_test SOURCES boundary_study_test.cpp DEPS tumbledock::boundary tumbledock::study tumbledock::report)
tumbledock_add_test(boundary_check_test SOURCES boundary_check_test.cpp
  DEPS tumbledock::boundary tumbledock::study tumbledock::report OpenMP::OpenMP_CXX)
