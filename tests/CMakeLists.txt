# One folder per src/ layer; each adds its own test executables with tumbledock_add_test.
add_subdirectory(math)
add_subdirectory(riccati)
add_subdirectory(dynamics)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(study)
add_subdirectory(cli)
add_subdirectory(analysis)
