# End-to-end tests of the executable, run as a user runs it.
tumbledock_add_test(cli_bad_input_test SOURCES bad_input_test.cpp DEPS nlohmann_json::nlohmann_json)
tumbledock_add_test(cli_drift_study_test SOURCES drift_study_test.cpp DEPS tumbledock::dynamics nlohmann_json::nlohmann_json)
add_dependencies(cli_bad_input_test tumbledock)
# Inputs the gallery cannot hold (NUL byte, FIFO, /dev/zero, oversized file) and --threads limits.
tumbledock_add_test(cli_input_file_test SOURCES input_file_test.cpp DEPS tumbledock::core)
add_dependencies(cli_input_file_test tumbledock)
add_dependencies(cli_drift_study_test tumbledock)
tumbledock_add_test(cli_html_report_test SOURCES html_report_browser_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_html_report_test tumbledock)
# Hostile study text (names, labels) never executes through the figure scripts.
tumbledock_add_test(cli_hostile_text_test SOURCES hostile_text_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_hostile_text_test tumbledock)
# The probabilistic kinds end to end: thread-count independence and what their reports promise.
tumbledock_add_test(cli_probabilistic_study_test SOURCES probabilistic_study_test.cpp
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_probabilistic_study_test tumbledock)
# A run whose state becomes non-finite: recorded, with a report that passes its schema.
tumbledock_add_test(cli_non_finite_run_test SOURCES non_finite_run_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_non_finite_run_test tumbledock)
# Every kind killed and resumed (restart.jsonl).
tumbledock_add_test(cli_resume_test SOURCES resume_test.cpp
  DEPS nlohmann_json::nlohmann_json tumbledock::test_support)
add_dependencies(cli_resume_test tumbledock)
# The MPI backend end to end (needs mpirun: openmpi-bin).
if(TUMBLEDOCK_MPI AND MPIEXEC_EXECUTABLE)
  tumbledock_add_test(cli_mpi_test SOURCES mpi_test.cpp
    DEPS nlohmann_json::nlohmann_json tumbledock::test_support)
  target_compile_definitions(cli_mpi_test PRIVATE TUMBLEDOCK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(cli_mpi_test tumbledock)
endif()
# Outputs stay where they are told (issue 17): links inside the folder, the lock, foreign and
# read-only folders, leftovers, failed writes, report.html's figures.
tumbledock_add_test(cli_output_folder_test SOURCES output_folder_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_output_folder_test tumbledock)
