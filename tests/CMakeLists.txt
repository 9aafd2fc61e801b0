# SPDX-License-Identifier: GPL-3.0-or-later
# Check unit and model-level tests (tests/check_*.c), deliberately broken
# plugins for the loader (tests/plugins/*.c), and CLI tests (tests/cli/*.sh).

set(CC_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/plugins)
file(GLOB CC_TEST_PLUGINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*.c)
foreach(src ${CC_TEST_PLUGINS})
  get_filename_component(name ${src} NAME_WE)
  add_library(testplugin_${name} MODULE ${src})
  target_include_directories(testplugin_${name} PRIVATE ${CMAKE_SOURCE_DIR}/include)
  set_target_properties(testplugin_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${CC_TEST_PLUGIN_DIR} C_VISIBILITY_PRESET hidden)
  list(APPEND CC_TEST_PLUGIN_TARGETS testplugin_${name})
endforeach()
# Those that end the process as soon as they are opened or asked for their
# descriptors live apart, so that listing the test plugin folder stays safe.
foreach(name entry_segv load_exit)
  set_target_properties(testplugin_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CC_TEST_PLUGIN_DIR}/on_load)
endforeach()

set(CC_PLUGIN_TARGETS "")
foreach(src ${CC_PLUGIN_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(kind ${dir} NAME)
  list(APPEND CC_PLUGIN_TARGETS plugin_${kind}_${name})
endforeach()

file(GLOB CC_CHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/check_*.c)
foreach(src ${CC_CHECK_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    CC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CC_TEST_PLUGIN_DIR="${CC_TEST_PLUGIN_DIR}"
    CC_BUILD_PLUGIN_DIR="${CC_PLUGIN_BUILD_DIR}"
    CC_EXE="$<TARGET_FILE:cellclutch>")
  target_link_libraries(${name} PRIVATE cellclutch_core cellclutch_static_plugins PkgConfig::CHECK)
  if(CC_TEST_PLUGIN_TARGETS)
    add_dependencies(${name} ${CC_TEST_PLUGIN_TARGETS})
  endif()
  add_dependencies(${name} cellclutch ${CC_PLUGIN_TARGETS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CK_DEFAULT_TIMEOUT=600")
endforeach()

file(GLOB CC_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CC_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:cellclutch> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
add_subdirectory(bench)
