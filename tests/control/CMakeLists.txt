# tests for src/control
