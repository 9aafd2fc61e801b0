# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks: built with the tests, run by tests/bench/run.sh, never by ctest.
add_executable(bench_step bench_step.c)
target_link_libraries(bench_step PRIVATE cellclutch_core cellclutch_static_plugins)

# Error against dt for both probability forms (tests/bench/ACCURACY.md); a
# plot of error against wall time when cairo is there.
add_executable(accuracy accuracy.c)
target_compile_definitions(accuracy PRIVATE CC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(accuracy PRIVATE cellclutch_core cellclutch_static_plugins)
pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
if(CAIRO_FOUND)
  target_compile_definitions(accuracy PRIVATE CC_HAVE_CAIRO=1)
  target_link_libraries(accuracy PRIVATE PkgConfig::CAIRO)
endif()

# GSL's general minimisers against the exact equilibrium solve.
add_executable(multimin multimin.c)
target_link_libraries(multimin PRIVATE cellclutch_core cellclutch_static_plugins)
