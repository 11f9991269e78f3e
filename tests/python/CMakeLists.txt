# pytest files of the Python package (python/), each one ctest test, run by Debian's python3 with
# the build tree's package on PYTHONPATH and the CLI beside it (the tests compare the two).
if(NOT TARGET _tumbledock)
  return()
endif()
execute_process(COMMAND ${TUMBLEDOCK_PYTHON_EXECUTABLE} -c "import pytest, h5py"
                RESULT_VARIABLE _pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(_pytest_missing)
  message(STATUS "Python tests: off (needs python3-pytest and python3-h5py: scripts/install-deps.sh)")
  return()
endif()
foreach(name study_test run_test evaluate_test export_test)
  add_test(NAME python_${name}
    COMMAND ${TUMBLEDOCK_PYTHON_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  set_tests_properties(python_${name} PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${TUMBLEDOCK_PYTHON_DIR};TUMBLEDOCK_EXE=$<TARGET_FILE:tumbledock>;TUMBLEDOCK_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=2")
endforeach()
# evaluate_test measures 1 against 2 threads: nothing else may run beside it (ctest -j).
set_tests_properties(python_evaluate_test PROPERTIES RUN_SERIAL TRUE PROCESSORS 2)
# The example runs as the README says (its figure and optimisation into the build tree), so a
# change of the API that breaks it fails here.
add_test(NAME python_example_test
  COMMAND ${TUMBLEDOCK_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/sweep_and_optimise.py
          ${CMAKE_CURRENT_BINARY_DIR}/example_out)
set_tests_properties(python_example_test PROPERTIES TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${TUMBLEDOCK_PYTHON_DIR};MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/matplotlib")
