# boundary: saturation boundaries (issue 6) — a safeguarded root finder along the spin magnitude,
# Ceres surface fits of ω_crit, and the boundary run (root searches of inner worst-case searches,
# independent checks, verification rounds).
tumbledock_add_library(boundary
  SOURCES root_finder.cpp surface_model.cpp surface_fit.cpp surface_cross_validation.cpp
          boundary_settings.cpp boundary_study.cpp point_search.cpp point_record.cpp
  DEPS tumbledock::search tumbledock::analysis tumbledock::engine Eigen3::Eigen Ceres::ceres
       nlohmann_json::nlohmann_json)
