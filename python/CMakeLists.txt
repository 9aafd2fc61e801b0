# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package's tests (python/tests, pytest), its example notebook
# executed (nbclient), and the README's install command in a fresh venv.
# They need Debian's python3 with the packages of .ci/packages. Not in a
# sanitizer build: an ASan-instrumented library cannot be loaded into an
# uninstrumented python3 (the CLI and C tests cover that build).

# Debian's interpreter first (another python3 may come first on PATH).
find_program(CELLCLUTCH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CELLCLUTCH_PYTHON)
  find_program(CELLCLUTCH_PYTHON NAMES python3 REQUIRED)
endif()

set(CC_PY_ENV
  "CELLCLUTCH_LIBRARY=$<TARGET_FILE:libcellclutch>"
  "CELLCLUTCH_EXE=$<TARGET_FILE:cellclutch>"
  "CELLCLUTCH_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "MPLBACKEND=Agg"
  "PYDEVD_DISABLE_FILE_VALIDATION=1")

add_test(NAME python_pytest
  COMMAND ${CELLCLUTCH_PYTHON} -m pytest -q -p no:cacheprovider -W error::pytest.PytestUnraisableExceptionWarning
          ${CMAKE_CURRENT_SOURCE_DIR}/tests)
add_test(NAME python_notebook
  COMMAND ${CELLCLUTCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_notebook.py
          ${CMAKE_CURRENT_SOURCE_DIR}/examples/fig2.ipynb ${CMAKE_CURRENT_BINARY_DIR}/notebook)
add_test(NAME python_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_check.sh ${CELLCLUTCH_PYTHON}
          ${CMAKE_SOURCE_DIR} $<TARGET_FILE:libcellclutch> ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(python_pytest python_notebook PROPERTIES ENVIRONMENT "${CC_PY_ENV}"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_install PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
