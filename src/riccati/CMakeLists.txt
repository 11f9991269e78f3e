# src/riccati: algebraic Riccati solvers (see care.h, docs/riccati.md).
tumbledock_add_library(riccati
  SOURCES care.cpp care_schur.cpp care_doubling.cpp care_warm_start.cpp max_real_eigenvalue.cpp
  DEPS tumbledock::core tumbledock::math tumbledock::lapacke)
