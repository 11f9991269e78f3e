tumbledock_add_library(math
  SOURCES rotation.cpp
  DEPS tumbledock::core)
