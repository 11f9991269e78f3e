tumbledock_add_library(core
  SOURCES error.cpp atomic_file.cpp safe_file.cpp format.cpp
  DEPS Eigen3::Eigen)
