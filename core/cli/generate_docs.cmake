# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the man page and the bash completion script that the executable
# prints from the tables of its command line (cellclutch --man and
# --completion): cmake -DEXE=... -DMAN=... -DCOMPLETION=... -P generate_docs.cmake
function(print_to flag out)
  execute_process(COMMAND ${EXE} ${flag} OUTPUT_FILE ${out}.tmp RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(REMOVE ${out}.tmp)
    message(FATAL_ERROR "${EXE} ${flag} failed (${rc})")
  endif()
  file(RENAME ${out}.tmp ${out})
endfunction()
print_to(--man ${MAN})
print_to(--completion ${COMPLETION})
