# src/control: see STYLE.md for its place in the layering
tumbledock_add_library(control
  SOURCES
    relative_state.cpp
    sdc_factorisation.cpp
    sdre_controller.cpp
    command_limits.cpp
    weight_design.cpp
  DEPS tumbledock::riccati tumbledock::dynamics)
