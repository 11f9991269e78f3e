# Google Benchmark programs: one executable per program, linking benchmark::benchmark.
# Run them single-threaded with --benchmark_repetitions=N and compare medians.
#
# tumbledock_add_bench(name SOURCES ... DEPS ...): the sources compile as the OBJECT library
# <name>_objects with the libraries' precompiled header (tumbledock_pch: -fPIC like the libraries
# they time, which is all the PCH asks), and link into the executable <name>.
function(tumbledock_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name}_objects OBJECT ${ARG_SOURCES})
  target_link_libraries(${name}_objects PRIVATE ${ARG_DEPS} benchmark::benchmark)
  tumbledock_target_defaults(${name}_objects)
  tumbledock_reuse_pch(${name}_objects tumbledock_pch ${ARG_DEPS})
  add_executable(${name})
  target_link_libraries(${name} PRIVATE ${name}_objects)
  tumbledock_target_defaults(${name})
endfunction()

# CARE solvers vs SLICOT, and one whole nominal docking run, in one program so that the ratios
# come from one run. Needs the SLICOT oracle of tests/riccati (built with the tests).
if(TARGET tumbledock_riccati_test_support)
  tumbledock_add_bench(riccati_bench
    SOURCES riccati_bench.cpp docking_bench.cpp
    DEPS tumbledock::riccati tumbledock::study tumbledock_riccati_test_support)
endif()

# Campaign engine: a reduced spherical Monte Carlo on 1 and 2 threads (speed-up), issue 4.
tumbledock_add_bench(campaign_bench SOURCES campaign_bench.cpp DEPS tumbledock::study)
