# Google Benchmark programs: one add_executable per program, linking benchmark::benchmark.
# Run them single-threaded with --benchmark_repetitions=N and compare medians.

# CARE solvers vs SLICOT, and one whole nominal docking run, in one program so that the ratios
# come from one run. Needs the SLICOT oracle of tests/riccati (built with the tests).
if(TARGET tumbledock_riccati_test_support)
  add_executable(riccati_bench riccati_bench.cpp docking_bench.cpp)
  target_link_libraries(riccati_bench PRIVATE
    tumbledock::riccati tumbledock::study tumbledock_riccati_test_support benchmark::benchmark)
  tumbledock_target_defaults(riccati_bench)
endif()

# Campaign engine: a reduced spherical Monte Carlo on 1 and 2 threads (speed-up), issue 4.
add_executable(campaign_bench campaign_bench.cpp)
target_link_libraries(campaign_bench PRIVATE tumbledock::study benchmark::benchmark)
tumbledock_target_defaults(campaign_bench)
