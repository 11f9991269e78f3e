# CMake generated Testfile for 
# Source directory: /work/main
# Build directory: /work/main/build
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("src/core")
subdirs("src/math")
subdirs("src/riccati")
subdirs("src/dynamics")
subdirs("src/control")
subdirs("src/sim")
subdirs("src/analysis")
subdirs("src/study")
subdirs("src/report")
subdirs("src/cli")
subdirs("tests")
subdirs("bench")
