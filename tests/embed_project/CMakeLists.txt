# SPDX-License-Identifier: GPL-3.0-or-later
# tests/embed_example.c built against an installed cellclutch through its
# CMake package (tests/cli/embed_install.sh).
cmake_minimum_required(VERSION 3.18)
project(embed_example LANGUAGES C)
find_package(cellclutch REQUIRED)
add_executable(embed_example ${EXAMPLE_SOURCE})
target_link_libraries(embed_example PRIVATE cellclutch::cellclutch)
