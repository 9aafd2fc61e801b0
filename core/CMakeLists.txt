# SPDX-License-Identifier: GPL-3.0-or-later
# The rooms of the core, one object library per folder. Each room names the
# rooms it may use (its include paths come only from them) and the system
# libraries it links; the arrows point down this list, and nothing points at
# the engine's room from below:
#
#   cli       main, one file per subcommand, plugin-check, new-plugin
#   library   include/cellclutch/engine.h: the embedding API
#   analysis  analyze and plot (cairo, fontconfig)
#   run       run, ensembles (OpenMP, MPI), checkpointed runs
#   model     YAML, the schema, --set, sweeps, the plugin registry (libyaml, dl)
#   io        HDF5 writer and reader, merge, summary JSON, sample buffer, the
#             checkpoint file (HDF5)
#   engine    state, stages, equilibrium, RNG, the kinds (GSL, include/ only)
#   provenance  the build's commit, compiler and flags, the libraries' versions,
#             plugin files' digests (GSL, HDF5, libyaml: their versions only)
#   system    paths, temporary files, SHA-256, interrupts (nettle, dl)

# ---- the embedded default model -------------------------------------------
set(CC_DEFAULT_MODEL ${CMAKE_SOURCE_DIR}/models/cluster50_random.yaml)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/default_model.c
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CC_DEFAULT_MODEL} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/default_model.c
          -P ${CMAKE_SOURCE_DIR}/core/model/embed.cmake
  DEPENDS ${CC_DEFAULT_MODEL} ${CMAKE_SOURCE_DIR}/core/model/embed.cmake
  COMMENT "Embedding the default model")

# ---- the starting files of `cellclutch new-plugin` ---------------------------
# One template per kind, named after it: the kinds come from the C table
# (core/engine/plugin_kinds.c), which names each kind's template file.
file(GLOB CC_TEMPLATE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/cli/plugin_templates/*.c)
set(CC_KINDS "")
foreach(file ${CC_TEMPLATE_FILES})
  get_filename_component(kind ${file} NAME_WE)
  list(APPEND CC_KINDS ${kind})
endforeach()
string(REPLACE ";" "," CC_KINDS_CSV "${CC_KINDS}")
set(CC_KINDS ${CC_KINDS} PARENT_SCOPE) # for the CMake package (cellclutchConfig.cmake.in)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/plugin_templates.c
  COMMAND ${CMAKE_COMMAND} -DINPUT_DIR=${CMAKE_SOURCE_DIR}/core/cli/plugin_templates
          -DKINDS=${CC_KINDS_CSV} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/plugin_templates.c
          -P ${CMAKE_SOURCE_DIR}/core/cli/embed_templates.cmake
  DEPENDS ${CC_TEMPLATE_FILES} ${CMAKE_SOURCE_DIR}/core/cli/embed_templates.cmake
  COMMENT "Embedding the plugin templates")

# ---- where the build came from (core/provenance) ------------------------------
# The build type, compiler and flags at configure time; the source commit and
# whether tracked files were modified at every build (build_info.cmake
# rewrites generated/build_info.c only when they changed).
string(TOUPPER "${CMAKE_BUILD_TYPE}" cc_build_type_upper)
get_directory_property(cc_compile_options COMPILE_OPTIONS)
list(JOIN cc_compile_options " " cc_compile_options)
set(CC_BUILD_FLAGS "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${cc_build_type_upper}} ${cc_compile_options}")
string(REGEX REPLACE "  +" " " CC_BUILD_FLAGS "${CC_BUILD_FLAGS}")
string(STRIP "${CC_BUILD_FLAGS}" CC_BUILD_FLAGS)
string(REPLACE "\\" "\\\\" CC_BUILD_FLAGS "${CC_BUILD_FLAGS}")
string(REPLACE "\"" "\\\"" CC_BUILD_FLAGS "${CC_BUILD_FLAGS}")
set(CC_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
set(CC_BUILD_COMPILER "${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION}")
set(CC_GIT_COMMIT "@CC_GIT_COMMIT@")     # filled at build time
set(CC_GIT_MODIFIED "@CC_GIT_MODIFIED@")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/provenance/build_info.c.in
  ${CMAKE_BINARY_DIR}/generated/build_info.c.in @ONLY)
add_custom_target(cc_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DINPUT=${CMAKE_BINARY_DIR}/generated/build_info.c.in
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/build_info.c
          -P ${CMAKE_CURRENT_SOURCE_DIR}/provenance/build_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_info.c
  COMMENT "Recording the source commit")

# ---- the rooms -----------------------------------------------------------------
set(CC_ROOM_DEFINITIONS
  CELLCLUTCH_BUILDING_LIBRARY=1
  CELLCLUTCH_BUILD_DIR="${CMAKE_BINARY_DIR}"
  CELLCLUTCH_BUILD_PLUGIN_DIR="${CC_PLUGIN_BUILD_DIR}"
  CELLCLUTCH_INSTALL_PLUGIN_DIR="${CC_PLUGIN_INSTALL_DIR}"
  CELLCLUTCH_PLUGIN_DIR_FROM_BIN="${CC_PLUGIN_DIR_FROM_BIN}"
  CELLCLUTCH_PLUGIN_DIR_FROM_LIB="${CC_PLUGIN_DIR_FROM_LIB}"
  CELLCLUTCH_PKGCONFIG_DIR_FROM_BIN="${CC_PKGCONFIG_DIR_FROM_BIN}")

# cc_room(NAME [EXTRA_SOURCES...] USES rooms... LINKS libraries...)
function(cc_room name)
  cmake_parse_arguments(R "" "" "SOURCES;USES;LINKS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.c)
  list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/program.c)
  add_library(cc_${name} OBJECT ${sources} ${R_SOURCES})
  set_target_properties(cc_${name} PROPERTIES C_VISIBILITY_PRESET hidden)
  target_include_directories(cc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name}
    ${CMAKE_SOURCE_DIR}/include)
  target_compile_definitions(cc_${name} PRIVATE ${CC_ROOM_DEFINITIONS})
  foreach(room ${R_USES})
    target_link_libraries(cc_${name} PUBLIC cc_${room})
  endforeach()
  target_link_libraries(cc_${name} PUBLIC ${R_LINKS})
endfunction()

set(CC_RUN_LINKS Threads::Threads)
if(CELLCLUTCH_OPENMP)
  find_package(OpenMP COMPONENTS C)
  if(OpenMP_C_FOUND)
    list(APPEND CC_RUN_LINKS OpenMP::OpenMP_C)
  else()
    message(STATUS "OpenMP not found: samples run on one thread")
  endif()
endif()
if(CELLCLUTCH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  list(APPEND CC_RUN_LINKS MPI::MPI_C)
endif()

cc_room(system LINKS PkgConfig::NETTLE ${CMAKE_DL_LIBS})
cc_room(engine LINKS PkgConfig::GSL m)
cc_room(provenance SOURCES ${CMAKE_BINARY_DIR}/generated/build_info.c
  USES system LINKS PkgConfig::GSL PkgConfig::HDF5 PkgConfig::YAML PkgConfig::DEFLATE Threads::Threads)
add_dependencies(cc_provenance cc_build_info)
cc_room(io USES engine provenance system LINKS PkgConfig::HDF5 PkgConfig::DEFLATE m)
cc_room(model SOURCES ${CMAKE_BINARY_DIR}/generated/default_model.c
  USES engine system LINKS PkgConfig::YAML ${CMAKE_DL_LIBS} m)
cc_room(run USES engine io provenance system LINKS ${CC_RUN_LINKS})
cc_room(analysis USES io model system LINKS PkgConfig::CAIRO PkgConfig::FONTCONFIG m)
cc_room(library USES analysis model run io engine system)
cc_room(cli SOURCES ${CMAKE_BINARY_DIR}/generated/plugin_templates.c
  USES library analysis model run io engine provenance system)
if(CELLCLUTCH_MPI)
  # every room that asks whether MPI is there sees the same answer
  foreach(room run cli library)
    target_compile_definitions(cc_${room} PUBLIC CC_HAVE_MPI=1)
  endforeach()
endif()

set(CC_ROOMS system provenance engine io model run analysis library cli)
set(CC_ROOM_TARGETS "")
foreach(room ${CC_ROOMS})
  list(APPEND CC_ROOM_TARGETS cc_${room})
endforeach()

# Every room's objects, for the tests (which reach internals).
if(CELLCLUTCH_TESTS)
  add_library(cellclutch_core STATIC)
  target_link_libraries(cellclutch_core PUBLIC ${CC_ROOM_TARGETS})
endif()

add_library(libcellclutch SHARED)
add_library(cellclutch::cellclutch ALIAS libcellclutch)
target_link_libraries(libcellclutch PRIVATE ${CC_ROOM_TARGETS})
target_include_directories(libcellclutch INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_options(libcellclutch PRIVATE -Wl,--no-undefined)
set_target_properties(libcellclutch PROPERTIES OUTPUT_NAME cellclutch EXPORT_NAME cellclutch
  VERSION ${PROJECT_VERSION} SOVERSION 1 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
