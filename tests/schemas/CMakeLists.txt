# Schemas cross-checked: valijson (the tool's path) and python3-jsonschema (independent).
# Debian's interpreter first: its python3-jsonschema is the one scripts/install-deps.sh installs.
find_program(TUMBLEDOCK_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TUMBLEDOCK_PYTHON3)
  find_program(TUMBLEDOCK_PYTHON3 NAMES python3)
endif()
tumbledock_add_test(schema_crosscheck_test SOURCES schema_crosscheck_test.cpp DEPS tumbledock::study)
target_compile_definitions(schema_crosscheck_test PRIVATE TUMBLEDOCK_PYTHON3="${TUMBLEDOCK_PYTHON3}")
