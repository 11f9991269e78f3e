tumbledock_add_library(sim
  SOURCES simulation.cpp
  DEPS tumbledock::control tumbledock::dynamics)
