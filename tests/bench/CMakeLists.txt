# Benchmarks: built, never run by ctest.
