# src/dynamics: see STYLE.md for its place in the layering
tumbledock_add_library(dynamics
  SOURCES
    actuators.cpp
    kepler_orbit.cpp
    plant.cpp
    relative_translation.cpp
    rigid_body.cpp
  DEPS tumbledock::core tumbledock::math)
