# Files inside an output folder: temporary names, links never followed, failures leave nothing.
tumbledock_add_test(core_safe_file_test SOURCES safe_file_test.cpp DEPS tumbledock::core)
