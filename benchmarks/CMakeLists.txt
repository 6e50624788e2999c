# Benchmarks: executables that print particles, steps, wall time and throughput (not timed tests).
# Every executable added here links sph_warnings PRIVATE (checked by the top-level CMakeLists.txt).
