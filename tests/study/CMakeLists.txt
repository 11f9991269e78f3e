# tests for src/study
