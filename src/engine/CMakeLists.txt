# engine: evaluate a batch of independent points (failures as data, progress, cancellation); the
# thread backend (OpenMP) and the only place threads start.
tumbledock_add_library(engine
  SOURCES batch.cpp
  DEPS tumbledock::core
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
