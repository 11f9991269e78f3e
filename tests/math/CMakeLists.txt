tumbledock_add_test(math_rotation_test SOURCES rotation_test.cpp DEPS tumbledock::math)
