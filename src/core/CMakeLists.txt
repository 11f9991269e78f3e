tumbledock_add_library(core
  SOURCES error.cpp
  DEPS Eigen3::Eigen)
