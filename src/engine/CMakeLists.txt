# engine: evaluate a batch of independent points (failures as data, progress, cancellation); the
# thread backend (OpenMP) and the only place threads start.
tumbledock_add_library(engine
  SOURCES batch.cpp batch_distributed.cpp ranks.cpp
  DEPS tumbledock::core
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
# The MPI backend (engine/ranks.h): optional, one binary either way.
if(TUMBLEDOCK_MPI)
  target_link_libraries(tumbledock_engine PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tumbledock_engine PRIVATE TUMBLEDOCK_HAVE_MPI=1)
endif()
