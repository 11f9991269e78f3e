# The fuzz harnesses' committed inputs (fuzz/corpus, fuzz/regressions) replayed through their entry
# functions in the normal build, so that a fixed fuzz crash stays fixed without clang.
tumbledock_add_test(fuzz_inputs_test SOURCES fuzz_inputs_test.cpp DEPS tumbledock::fuzz_entries)
