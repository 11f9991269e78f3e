# The `tumbledock` Python package (docs/python.md): the compiled module _tumbledock (pybind11,
# Debian's pybind11-dev) beside tumbledock/__init__.py, in build/python/ (PYTHONPATH=build/python)
# and installed by `cmake --install` into TUMBLEDOCK_PYTHON_INSTALL_DIR. Off, with a message, when
# pybind11 or Python's headers or numpy are missing, and in sanitizer builds (an ASan library
# cannot be loaded into an uninstrumented python3).
if(TUMBLEDOCK_SANITIZE OR TUMBLEDOCK_FUZZ)
  message(STATUS "Python module: off in sanitizer and fuzz builds")
  return()
endif()
# Debian's interpreter, not the first python3 on PATH (which may lack numpy: LIBRARIES.md).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python_FOUND AND Python_NumPy_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
# AUTO (not a boolean option cached at the first configure): a build tree configured before
# install-deps.sh added pybind11 gets the module at its next configure.
set(TUMBLEDOCK_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when found), ON, OFF")
if(NOT TUMBLEDOCK_PYTHON OR (TUMBLEDOCK_PYTHON STREQUAL "AUTO" AND NOT pybind11_FOUND))
  message(STATUS "Python module: off (TUMBLEDOCK_PYTHON=OFF, or pybind11-dev, python3-dev or "
                 "python3-numpy missing: scripts/install-deps.sh)")
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "TUMBLEDOCK_PYTHON=ON but pybind11 (pybind11-dev) or numpy was not found")
endif()

# NO_EXTRAS: no link-time optimisation (the static libraries are not LTO objects, and LTO's
# serial link took minutes here) and no stripping; hidden visibility is set below instead.
pybind11_add_module(_tumbledock NO_EXTRAS module.cpp conversions.cpp study_bindings.cpp
                    run_bindings.cpp evaluate_bindings.cpp)
set_target_properties(_tumbledock PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_link_libraries(_tumbledock PRIVATE tumbledock::app tumbledock::tabular)
tumbledock_target_defaults(_tumbledock)
set(TUMBLEDOCK_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "the importable package's folder")
set(TUMBLEDOCK_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is for")
set_target_properties(_tumbledock PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TUMBLEDOCK_PYTHON_DIR}/tumbledock)

# The pure-Python half, copied beside the module whenever it changes.
set(_package_sources __init__.py _results.py)
set(_package_copies "")
foreach(file IN LISTS _package_sources)
  set(copy ${TUMBLEDOCK_PYTHON_DIR}/tumbledock/${file})
  add_custom_command(OUTPUT ${copy}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/tumbledock/${file} ${copy}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tumbledock/${file})
  list(APPEND _package_copies ${copy})
endforeach()
add_custom_target(tumbledock_python_package ALL DEPENDS ${_package_copies})
add_dependencies(_tumbledock tumbledock_python_package)

set(TUMBLEDOCK_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the tumbledock package (relative: to the prefix)")
install(TARGETS _tumbledock LIBRARY DESTINATION ${TUMBLEDOCK_PYTHON_INSTALL_DIR}/tumbledock)
list(TRANSFORM _package_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/tumbledock/)
install(FILES ${_package_sources} DESTINATION ${TUMBLEDOCK_PYTHON_INSTALL_DIR}/tumbledock)
