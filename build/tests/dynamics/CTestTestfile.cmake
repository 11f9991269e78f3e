# CMake generated Testfile for 
# Source directory: /work/main/tests/dynamics
# Build directory: /work/main/build/tests/dynamics
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build/tests/dynamics/dynamics_kepler_orbit_test[1]_include.cmake")
include("/work/main/build/tests/dynamics/dynamics_relative_translation_test[1]_include.cmake")
include("/work/main/build/tests/dynamics/dynamics_rigid_body_test[1]_include.cmake")
include("/work/main/build/tests/dynamics/dynamics_plant_test[1]_include.cmake")
