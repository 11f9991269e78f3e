# CMake generated Testfile for 
# Source directory: /work/main/tests/math
# Build directory: /work/main/build/tests/math
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build/tests/math/math_rotation_test[1]_include.cmake")
