# SPDX-License-Identifier: GPL-3.0-or-later
# The loader fuzzer (-DCELLCLUTCH_FUZZ=ON, clang only): see README "Fuzzing".
add_executable(fuzz_model fuzz_model.c)
target_link_libraries(fuzz_model PRIVATE cellclutch_core cellclutch_static_plugins)
target_compile_options(fuzz_model PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_model PRIVATE -fsanitize=fuzzer)
# A short pass over the seed corpus and whatever it finds in 20 s, as a test.
add_test(NAME fuzz_model_short
  COMMAND fuzz_model -max_total_time=20 -max_len=4096 -timeout=10
          ${CMAKE_CURRENT_BINARY_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus)

# The plot fuzzer: chart CSV text and decoded kymograph, centre-of-mass and
# profile data drawn to a small image in memory.
add_executable(fuzz_plot fuzz_plot.c)
target_link_libraries(fuzz_plot PRIVATE cellclutch_core cellclutch_static_plugins)
target_compile_options(fuzz_plot PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_plot PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz_plot_short
  COMMAND fuzz_plot -max_total_time=20 -max_len=4096 -timeout=10
          ${CMAKE_CURRENT_BINARY_DIR}/corpus_plot ${CMAKE_CURRENT_SOURCE_DIR}/corpus_plot)
set_tests_properties(fuzz_plot_short PROPERTIES ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_plot.supp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_plot)

# The checkpoint reader and validator (fuzz_checkpoint.c); the corpus holds
# small real checkpoints without their digest, which the harness appends.
add_executable(fuzz_checkpoint fuzz_checkpoint.c)
target_link_libraries(fuzz_checkpoint PRIVATE cellclutch_core cellclutch_static_plugins)
target_compile_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz_checkpoint_short
  COMMAND fuzz_checkpoint -max_total_time=20 -max_len=65536 -timeout=10 -rss_limit_mb=2048
          ${CMAKE_CURRENT_BINARY_DIR}/corpus_checkpoint ${CMAKE_CURRENT_SOURCE_DIR}/corpus_checkpoint)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_checkpoint)

# The HDF5 readers' fuzzer (analyze, plot, merge) over file images and
# structure-aware edits of the seeds in corpus_h5/: see fuzz_h5.c.
add_executable(fuzz_h5 fuzz_h5.c)
target_link_libraries(fuzz_h5 PRIVATE cellclutch_core cellclutch_static_plugins)
target_compile_definitions(fuzz_h5 PRIVATE CC_H5_SEED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus_h5")
target_compile_options(fuzz_h5 PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_h5 PRIVATE -fsanitize=fuzzer)
# A fresh corpus and a fixed seed each time, so the pass is reproducible,
# over structure-aware edits only (CC_FUZZ_H5_EDITS_ONLY): HDF5 1.10 itself
# overflows or hangs on some corrupt bytes, which longer runs over raw bytes
# find (fuzz_h5.c); a crash, a leak or a broken guarantee fails the test.
add_test(NAME fuzz_h5_short
  COMMAND sh -c "rm -rf corpus_h5_run && mkdir corpus_h5_run && exec \"$0\" \"$@\" corpus_h5_run ${CMAKE_CURRENT_SOURCE_DIR}/corpus_h5"
          $<TARGET_FILE:fuzz_h5> -seed=1 -max_total_time=20 -max_len=65536 -timeout=20
          -rss_limit_mb=4096 -close_fd_mask=3)
set_tests_properties(fuzz_h5_short PROPERTIES
  ENVIRONMENT "CC_FUZZ_H5_EDITS_ONLY=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;ASAN_OPTIONS=allocator_may_return_null=1")
