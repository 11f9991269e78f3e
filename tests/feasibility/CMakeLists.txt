# The feasibility requirement table and verdict rules.
tumbledock_add_test(feasibility_requirements_test SOURCES requirements_test.cpp
  DEPS tumbledock::feasibility)
