# tests for src/riccati
