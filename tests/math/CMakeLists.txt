tumbledock_add_test(math_rotation_test SOURCES rotation_test.cpp DEPS tumbledock::math)
tumbledock_add_test(math_rk4_test SOURCES rk4_test.cpp DEPS tumbledock::math tumbledock::test_support)
