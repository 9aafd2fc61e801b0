# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.18)
project(cellclutch VERSION 0.1.0 LANGUAGES C)

# One build: the core library, the `cellclutch` executable, every plugin as
# its own shared object (and again in a static table for tests), the tests.

option(CELLCLUTCH_WERROR "Treat warnings as errors" OFF)
option(CELLCLUTCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CELLCLUTCH_TESTS "Build the tests" ON)
option(CELLCLUTCH_FUZZ "Build the libFuzzer harness of the model loader (clang)" OFF)
option(CELLCLUTCH_MPI "Build sweeps over MPI ranks (mpirun -n R cellclutch sweep ...)" OFF)
option(CELLCLUTCH_OPENMP "Run samples in parallel with OpenMP (when the compiler has it)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(CELLCLUTCH_WERROR)
  add_compile_options(-Werror)
endif()
if(CELLCLUTCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CELLCLUTCH_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CELLCLUTCH_FUZZ needs clang: configure with CC=clang")
  endif()
  # Coverage for the fuzzer everywhere; ASan and UBSan catch what it provokes.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)           # `plot` only
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)         # SHA-256 of checkpoints and plugin files
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig) # comes with libcairo2-dev
# The output's chunks are compressed with libdeflate into standard zlib streams
# (HDF5's own deflate filter reads them).
pkg_check_modules(DEFLATE IMPORTED_TARGET libdeflate)
if(NOT DEFLATE_FOUND)
  message(FATAL_ERROR "libdeflate not found (pkg-config libdeflate): apt-get install libdeflate-dev")
endif()
if(CELLCLUTCH_TESTS)
  pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)
endif()

set(CC_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/plugins)
# Where `cmake --install` puts the plugins, relative to the prefix; the
# installed executable finds them relative to itself (so an install under any
# --prefix works), and the pkg-config and CMake package files name the same
# folder.
set(CC_PLUGIN_INSTALL_RELDIR ${CMAKE_INSTALL_LIBDIR}/cellclutch/plugins)
set(CC_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_PREFIX}/${CC_PLUGIN_INSTALL_RELDIR})
file(RELATIVE_PATH CC_PLUGIN_DIR_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${CC_PLUGIN_INSTALL_RELDIR})
file(RELATIVE_PATH CC_PKGCONFIG_DIR_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- plugins: plugins/KIND/NAME.c -> plugins/KIND/NAME.so ----------------
file(GLOB CC_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/plugins/*/*.c)
set(CC_STATIC_DECLS "")
set(CC_STATIC_ROWS "")
set(CC_STATIC_SOURCES "")
foreach(src ${CC_PLUGIN_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(kind ${dir} NAME)
  set(target plugin_${kind}_${name})
  add_library(${target} MODULE ${src})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/include)
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${CC_PLUGIN_BUILD_DIR}/${kind}
    C_VISIBILITY_PRESET hidden)
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  target_link_libraries(${target} PRIVATE m)
  install(TARGETS ${target} LIBRARY DESTINATION ${CC_PLUGIN_INSTALL_RELDIR}/${kind})
  # The same source, compiled into the static table under a unique entry name.
  set(entry cc_plugin_entry_${kind}_${name})
  set_property(SOURCE ${src} APPEND PROPERTY OBJECT_DEPENDS "")
  string(APPEND CC_STATIC_DECLS "const cc_plugin_descriptor *${entry}(unsigned index);\n")
  string(APPEND CC_STATIC_ROWS "    {\"${kind}\", \"${name}\", ${entry}},\n")
  list(APPEND CC_STATIC_SOURCES ${src})
  list(APPEND CC_STATIC_ENTRIES "${src}|${entry}")
endforeach()
# Only the tests and fuzzers link the static table, so a build without them
# (README command 1) compiles each plugin once.
if(CELLCLUTCH_TESTS)
  configure_file(${CMAKE_SOURCE_DIR}/core/model/static_plugins.c.in ${CMAKE_BINARY_DIR}/generated/static_plugins.c @ONLY)
  add_library(cellclutch_static_plugins STATIC ${CMAKE_BINARY_DIR}/generated/static_plugins.c)
  target_include_directories(cellclutch_static_plugins PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/core/model
    ${CMAKE_SOURCE_DIR}/core/engine)
  foreach(row ${CC_STATIC_ENTRIES})
    string(REPLACE "|" ";" parts ${row})
    list(GET parts 0 src)
    list(GET parts 1 entry)
    set(obj static_${entry})
    add_library(${obj} OBJECT ${src})
    target_include_directories(${obj} PRIVATE ${CMAKE_SOURCE_DIR}/include)
    target_compile_definitions(${obj} PRIVATE CC_PLUGIN_STATIC_ENTRY=${entry})
    set_target_properties(${obj} PROPERTIES C_VISIBILITY_PRESET hidden)
    target_sources(cellclutch_static_plugins PRIVATE $<TARGET_OBJECTS:${obj}>)
  endforeach()
  target_link_libraries(cellclutch_static_plugins PUBLIC m)
endif()

# ---- the core's rooms, libcellclutch and the executable ------------------------
# core/CMakeLists.txt: one object library per folder of core/, each with the
# include paths and libraries of the rooms it may use and no others, so the
# build refuses an arrow the architecture does not draw (README "Layout").
# The objects are compiled once, with hidden visibility: into libcellclutch
# (the shared library, which exports only include/cellclutch/engine.h's
# CELLCLUTCH_API functions) and into the static cellclutch_core the tests
# link to reach its internals. The executable is core/cli/program.c on top
# of libcellclutch.
file(RELATIVE_PATH CC_PLUGIN_DIR_FROM_LIB /${CMAKE_INSTALL_LIBDIR} /${CC_PLUGIN_INSTALL_RELDIR})
add_subdirectory(core)

add_executable(cellclutch ${CMAKE_SOURCE_DIR}/core/cli/program.c)
target_include_directories(cellclutch PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(cellclutch PRIVATE libcellclutch)
# The build's executable finds the build's library; the installed one the
# installed library, wherever the install prefix is.
file(RELATIVE_PATH CC_LIB_DIR_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(cellclutch PROPERTIES INSTALL_RPATH "$ORIGIN/${CC_LIB_DIR_FROM_BIN}")
install(TARGETS cellclutch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page and the bash completion, printed by the executable from the
# tables of its command line (core/cli/cli_table.h), so they cannot drift
# from what it accepts.
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/cellclutch.1 ${CMAKE_BINARY_DIR}/cellclutch.bash
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cellclutch> -DMAN=${CMAKE_BINARY_DIR}/cellclutch.1
          -DCOMPLETION=${CMAKE_BINARY_DIR}/cellclutch.bash
          -P ${CMAKE_SOURCE_DIR}/core/cli/generate_docs.cmake
  DEPENDS cellclutch ${CMAKE_SOURCE_DIR}/core/cli/generate_docs.cmake
  COMMENT "Writing the man page and the bash completion")
add_custom_target(cellclutch_docs ALL
  DEPENDS ${CMAKE_BINARY_DIR}/cellclutch.1 ${CMAKE_BINARY_DIR}/cellclutch.bash)
install(FILES ${CMAKE_BINARY_DIR}/cellclutch.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_BINARY_DIR}/cellclutch.bash
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME cellclutch)
install(TARGETS libcellclutch EXPORT cellclutchTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT cellclutchTargets NAMESPACE cellclutch::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cellclutch)
install(DIRECTORY include/cellclutch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# ---- what a plugin author builds against: pkg-config and a CMake package ----
# Both locate the prefix from where they are installed, so they stay right
# for `cmake --install build --prefix ANYWHERE`.
set(CC_PKGCONFIG_RELDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
set(CC_CMAKECONFIG_RELDIR ${CMAKE_INSTALL_LIBDIR}/cmake/cellclutch)
file(RELATIVE_PATH CC_PREFIX_FROM_PKGCONFIG /${CC_PKGCONFIG_RELDIR} /)
file(RELATIVE_PATH CC_PREFIX_FROM_CMAKECONFIG /${CC_CMAKECONFIG_RELDIR} /)
string(REGEX REPLACE "/$" "" CC_PREFIX_FROM_PKGCONFIG "${CC_PREFIX_FROM_PKGCONFIG}")
string(REGEX REPLACE "/$" "" CC_PREFIX_FROM_CMAKECONFIG "${CC_PREFIX_FROM_CMAKECONFIG}")
# The plugin ABI's major version, from the header that defines it.
file(STRINGS ${CMAKE_SOURCE_DIR}/include/cellclutch/plugin.h CC_ABI_LINE REGEX "^#define CC_ABI_MAJOR ")
string(REGEX REPLACE "^#define CC_ABI_MAJOR ([0-9]+).*" "\\1" CC_ABI_MAJOR "${CC_ABI_LINE}")
configure_file(${CMAKE_SOURCE_DIR}/core/library/cellclutch.pc.in ${CMAKE_BINARY_DIR}/generated/cellclutch.pc @ONLY)
configure_file(${CMAKE_SOURCE_DIR}/core/library/cellclutchConfig.cmake.in
  ${CMAKE_BINARY_DIR}/generated/cellclutchConfig.cmake @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/cellclutchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_BINARY_DIR}/generated/cellclutch.pc DESTINATION ${CC_PKGCONFIG_RELDIR})
install(FILES ${CMAKE_BINARY_DIR}/generated/cellclutchConfig.cmake
  ${CMAKE_BINARY_DIR}/generated/cellclutchConfigVersion.cmake
  DESTINATION ${CC_CMAKECONFIG_RELDIR})

# ---- tests ----------------------------------------------------------------
if(CELLCLUTCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(NOT CELLCLUTCH_SANITIZE AND NOT CELLCLUTCH_FUZZ)
    add_subdirectory(python) # the Python package's tests
  endif()
  if(CELLCLUTCH_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
