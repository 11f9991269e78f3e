# tests for src/dynamics
tumbledock_add_test(dynamics_kepler_orbit_test SOURCES kepler_orbit_test.cpp DEPS tumbledock::dynamics tumbledock::test_support)
tumbledock_add_test(dynamics_relative_translation_test SOURCES relative_translation_test.cpp DEPS tumbledock::dynamics tumbledock::test_support)
tumbledock_add_test(dynamics_rigid_body_test SOURCES rigid_body_test.cpp DEPS tumbledock::dynamics tumbledock::test_support)
tumbledock_add_test(dynamics_plant_test SOURCES plant_test.cpp DEPS tumbledock::dynamics tumbledock::test_support)
tumbledock_add_test(dynamics_actuators_test SOURCES actuators_test.cpp DEPS tumbledock::dynamics tumbledock::test_support)
