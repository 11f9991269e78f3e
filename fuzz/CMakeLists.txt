# The fuzz harnesses' entry functions (fuzz_entries.h): a library in every build, so that the
# normal build's tests/fuzz replays the committed corpus and regression inputs through them.
tumbledock_add_library(fuzz_entries SOURCES fuzz_entries.cpp
  DEPS tumbledock::study tumbledock::search tumbledock::analysis tumbledock::schema)
target_include_directories(tumbledock_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

if(NOT TUMBLEDOCK_FUZZ)
  return()
endif()
# -DTUMBLEDOCK_FUZZ=ON (clang): the libFuzzer executables. Every library they reach is compiled
# with -fsanitize=fuzzer-no-link,address,undefined (tumbledock_target_defaults); only these link
# libFuzzer's main (-fsanitize=fuzzer). scripts/fuzz.sh runs them.
foreach(harness study_reader journal_reader)
  add_executable(${harness}_fuzz ${harness}_fuzz.cpp)
  target_link_libraries(${harness}_fuzz PRIVATE tumbledock::fuzz_entries)
  tumbledock_target_defaults(${harness}_fuzz)
  target_compile_options(${harness}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()

# Each harness once over its seed corpus and every saved crash input (-runs=0: no mutation), so a
# fixed crash stays fixed. The normal build checks the same inputs with tests/fuzz.
foreach(kind study journal)
  set(harness ${kind}_reader_fuzz)
  add_test(NAME ${harness}_inputs_test
    COMMAND ${harness} -runs=0 -rss_limit_mb=2048 -timeout=10
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${kind})
  set_tests_properties(${harness}_inputs_test PROPERTIES TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/scripts/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1:suppressions=${PROJECT_SOURCE_DIR}/scripts/ubsan.supp")
endforeach()
