# tests for src/dynamics
