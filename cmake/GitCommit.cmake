# Writes OUT (a header with kGitCommit) from the source tree's commit, "-modified" appended when
# the tracked sources differ from it. Run at build time (src/report/CMakeLists.txt), not at
# configure time: a report names the code that made it, not the commit the build was configured
# at. The file is rewritten only when its content changes, so an unchanged tree rebuilds nothing.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT commit)
  set(commit "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- src cmake CMakeLists.txt
                  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE modified)
  if(modified EQUAL 1)
    string(APPEND commit "-modified")
  endif()
endif()
set(content "#pragma once\n// Generated at build time by cmake/GitCommit.cmake: do not edit.\nnamespace tumbledock::report {\ninline constexpr const char kGitCommit[] = \"${commit}\";\n}  // namespace tumbledock::report\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL content)
  file(WRITE "${OUT}" "${content}")
endif()
