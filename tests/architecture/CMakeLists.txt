# The folder graph of src/ follows the layer order the build declares (no upward arrow, no cycle).
add_test(NAME architecture_layers_test
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DLAYERS=${TUMBLEDOCK_LAYERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# The check can fail: a fixture whose low layer includes its high one must be rejected.
add_test(NAME architecture_layers_rejects_upward_include_test
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/upward
          "-DLAYERS=low;high" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(architecture_layers_rejects_upward_include_test PROPERTIES
  PASS_REGULAR_EXPRESSION "src/low/low.h:3: includes high/, a layer above low")
# Below report/ nothing writes files but the evaluation journals; below app/ nothing writes to the
# console (docs/architecture.md).
add_test(NAME architecture_outputs_test
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DLAYERS=${TUMBLEDOCK_LAYERS}"
          -DFILES_FROM=report -DCONSOLE_FROM=app
          "-DJOURNALS=core/atomic_file.cpp;core/atomic_file.h;core/safe_file.cpp;core/safe_file.h;analysis/campaign.cpp;analysis/case_journal.cpp"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.cmake)
# The check can fail: a low layer that writes a file must be rejected.
add_test(NAME architecture_outputs_rejects_a_low_writer_test
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/writer
          "-DLAYERS=low;high;top" -DFILES_FROM=high -DCONSOLE_FROM=top
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.cmake)
set_tests_properties(architecture_outputs_rejects_a_low_writer_test PROPERTIES
  PASS_REGULAR_EXPRESSION "src/low/low.cpp:4: writes a file below high/")
