# tests for src/control
tumbledock_add_test(control_sdc_factorisation_test
  SOURCES sdc_factorisation_test.cpp
  DEPS tumbledock::control tumbledock::test_support)
tumbledock_add_test(control_sdre_controller_test
  SOURCES sdre_controller_test.cpp
  DEPS tumbledock::control tumbledock::test_support)
tumbledock_add_test(control_weight_design_test
  SOURCES weight_design_test.cpp
  DEPS tumbledock::control tumbledock::test_support)
tumbledock_add_test(control_command_limits_test
  SOURCES command_limits_test.cpp
  DEPS tumbledock::control)
