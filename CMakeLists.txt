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
configure_file(${CMAKE_SOURCE_DIR}/core/static_plugins.c.in ${CMAKE_BINARY_DIR}/generated/static_plugins.c @ONLY)
add_library(cellclutch_static_plugins STATIC ${CMAKE_BINARY_DIR}/generated/static_plugins.c)
target_include_directories(cellclutch_static_plugins PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/core)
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

# ---- the embedded default model -------------------------------------------
set(CC_DEFAULT_MODEL ${CMAKE_SOURCE_DIR}/models/cluster50_random.yaml)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/default_model.c
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CC_DEFAULT_MODEL} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/default_model.c
          -P ${CMAKE_SOURCE_DIR}/core/embed.cmake
  DEPENDS ${CC_DEFAULT_MODEL} ${CMAKE_SOURCE_DIR}/core/embed.cmake
  COMMENT "Embedding the default model")

# ---- the starting files of `cellclutch new-plugin` ---------------------------
set(CC_KINDS speed_load cil division boundary substrate)
string(REPLACE ";" "," CC_KINDS_CSV "${CC_KINDS}")
set(CC_TEMPLATE_FILES "")
foreach(kind ${CC_KINDS})
  list(APPEND CC_TEMPLATE_FILES ${CMAKE_SOURCE_DIR}/core/plugin_templates/${kind}.c)
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/plugin_templates.c
  COMMAND ${CMAKE_COMMAND} -DINPUT_DIR=${CMAKE_SOURCE_DIR}/core/plugin_templates
          -DKINDS=${CC_KINDS_CSV} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/plugin_templates.c
          -P ${CMAKE_SOURCE_DIR}/core/embed_templates.cmake
  DEPENDS ${CC_TEMPLATE_FILES} ${CMAKE_SOURCE_DIR}/core/embed_templates.cmake
  COMMENT "Embedding the plugin templates")

# ---- core library and executable -----------------------------------------
# The core is compiled once, with hidden visibility: into libcellclutch (the
# shared library, which exports only include/cellclutch/engine.h's
# CELLCLUTCH_API functions) and into the static cellclutch_core the tests
# link to reach its internals. The executable is core/program.c on top of
# libcellclutch.
file(GLOB CC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.c)
list(REMOVE_ITEM CC_CORE_SOURCES ${CMAKE_SOURCE_DIR}/core/program.c)
file(RELATIVE_PATH CC_PLUGIN_DIR_FROM_LIB /${CMAKE_INSTALL_LIBDIR} /${CC_PLUGIN_INSTALL_RELDIR})
add_library(cellclutch_objects OBJECT ${CC_CORE_SOURCES} ${CMAKE_BINARY_DIR}/generated/default_model.c
  ${CMAKE_BINARY_DIR}/generated/plugin_templates.c)
set_target_properties(cellclutch_objects PROPERTIES C_VISIBILITY_PRESET hidden)
target_include_directories(cellclutch_objects PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/core)
target_compile_definitions(cellclutch_objects PRIVATE
  CELLCLUTCH_BUILDING_LIBRARY=1
  CELLCLUTCH_BUILD_DIR="${CMAKE_BINARY_DIR}"
  CELLCLUTCH_BUILD_PLUGIN_DIR="${CC_PLUGIN_BUILD_DIR}"
  CELLCLUTCH_INSTALL_PLUGIN_DIR="${CC_PLUGIN_INSTALL_DIR}"
  CELLCLUTCH_PLUGIN_DIR_FROM_BIN="${CC_PLUGIN_DIR_FROM_BIN}"
  CELLCLUTCH_PLUGIN_DIR_FROM_LIB="${CC_PLUGIN_DIR_FROM_LIB}"
  CELLCLUTCH_PKGCONFIG_DIR_FROM_BIN="${CC_PKGCONFIG_DIR_FROM_BIN}")
set(CC_CORE_LIBS PkgConfig::GSL PkgConfig::YAML PkgConfig::HDF5 PkgConfig::CAIRO PkgConfig::FONTCONFIG
  PkgConfig::NETTLE Threads::Threads ${CMAKE_DL_LIBS} m)
# Parallel samples (core/ensemble.c); without OpenMP everything runs on one thread.
if(CELLCLUTCH_OPENMP)
  find_package(OpenMP COMPONENTS C)
  if(OpenMP_C_FOUND)
    list(APPEND CC_CORE_LIBS OpenMP::OpenMP_C)
  else()
    message(STATUS "OpenMP not found: samples run on one thread")
  endif()
endif()
if(CELLCLUTCH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  list(APPEND CC_CORE_LIBS MPI::MPI_C)
  target_compile_definitions(cellclutch_objects PUBLIC CC_HAVE_MPI=1)
endif()
target_link_libraries(cellclutch_objects PUBLIC ${CC_CORE_LIBS})

add_library(cellclutch_core STATIC)
target_link_libraries(cellclutch_core PUBLIC cellclutch_objects)

add_library(libcellclutch SHARED $<TARGET_OBJECTS:cellclutch_objects>)
add_library(cellclutch::cellclutch ALIAS libcellclutch)
target_link_libraries(libcellclutch PRIVATE ${CC_CORE_LIBS})
target_include_directories(libcellclutch INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_options(libcellclutch PRIVATE -Wl,--no-undefined)
set_target_properties(libcellclutch PROPERTIES OUTPUT_NAME cellclutch EXPORT_NAME cellclutch
  VERSION ${PROJECT_VERSION} SOVERSION 1)

add_executable(cellclutch ${CMAKE_SOURCE_DIR}/core/program.c)
target_include_directories(cellclutch PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(cellclutch PRIVATE libcellclutch)
# The build's executable finds the build's library; the installed one the
# installed library, wherever the install prefix is.
file(RELATIVE_PATH CC_LIB_DIR_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(cellclutch PROPERTIES INSTALL_RPATH "$ORIGIN/${CC_LIB_DIR_FROM_BIN}")
install(TARGETS cellclutch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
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
configure_file(${CMAKE_SOURCE_DIR}/core/cellclutch.pc.in ${CMAKE_BINARY_DIR}/generated/cellclutch.pc @ONLY)
configure_file(${CMAKE_SOURCE_DIR}/core/cellclutchConfig.cmake.in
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
