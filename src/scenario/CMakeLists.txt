# scenario: the typed settings of a simulation (defaults in the structs), the one catalogue of
# case parameters and how each is applied to a simulation.
tumbledock_add_library(scenario
  SOURCES simulation_spec.cpp simulation_run.cpp case_parameters.cpp auto_weights.cpp
          run_quantity.cpp
  DEPS tumbledock::sim)
