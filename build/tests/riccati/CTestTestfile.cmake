# CMake generated Testfile for 
# Source directory: /work/main/tests/riccati
# Build directory: /work/main/build/tests/riccati
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
