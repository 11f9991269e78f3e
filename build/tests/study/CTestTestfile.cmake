# CMake generated Testfile for 
# Source directory: /work/main/tests/study
# Build directory: /work/main/build/tests/study
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
