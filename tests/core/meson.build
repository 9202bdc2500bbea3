# tests for src/core
