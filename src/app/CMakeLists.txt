# app: run a study (every kind), rerun a campaign case, validate, regenerate report.html; the
# feasibility composition of the other kinds.
tumbledock_add_library(app
  SOURCES run_command.cpp run_estimate.cpp output_folder.cpp run_job.cpp run_feasibility.cpp evaluation_journal.cpp restart_journal.cpp progress_printer.cpp
          run_probabilistic.cpp rerun_command.cpp
          report_command.cpp export_command.cpp
  DEPS tumbledock::study tumbledock::report tumbledock::tabular)
target_compile_definitions(tumbledock_app PRIVATE TUMBLEDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
