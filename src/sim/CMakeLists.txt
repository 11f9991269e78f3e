tumbledock_add_library(sim
  SOURCES simulation.cpp run_diagnosis.cpp
  DEPS tumbledock::control tumbledock::dynamics)
