# boundary: saturation boundaries — a safeguarded root finder along the spin magnitude and
# Ceres surface fits of ω_crit (issue 6). No spacecraft words: study/ gives the meaning.
tumbledock_add_library(boundary
  SOURCES root_finder.cpp surface_fit.cpp parallel_points.cpp
  DEPS tumbledock::core Eigen3::Eigen Ceres::ceres OpenMP::OpenMP_CXX)

# The boundary study's run, report result and figures: above study/ and search/ (it runs the
# inner worst-case search), below cli/.
tumbledock_add_library(boundary_study
  SOURCES boundary_study.cpp point_search.cpp check_output.cpp boundary_output.cpp
  DEPS tumbledock::boundary tumbledock::search tumbledock::study tumbledock::report
       tumbledock::analysis nlohmann_json::nlohmann_json)
