# Benchmarks: built with the tests, run by tests/bench/run.sh, never by ctest.
add_executable(bench_step bench_step.c)
target_link_libraries(bench_step PRIVATE cellclutch_core cellclutch_static_plugins)
