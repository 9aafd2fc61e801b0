# SPDX-License-Identifier: GPL-3.0-or-later
# Run by every build (core/CMakeLists.txt): the commit of SOURCE_DIR and
# whether tracked files differ from it, into OUTPUT from INPUT (the build's
# type, compiler and flags already filled in at configure time). The file
# is rewritten only when its text changes, so an unchanged tree rebuilds
# nothing. Without a .git or a git program both are "unknown".
set(CC_GIT_COMMIT unknown)
set(CC_GIT_MODIFIED unknown)
if(EXISTS "${SOURCE_DIR}/.git")
  find_program(CC_GIT git)
  if(CC_GIT)
    execute_process(COMMAND "${CC_GIT}" -C "${SOURCE_DIR}" rev-parse --verify HEAD
      OUTPUT_VARIABLE commit RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(rc EQUAL 0 AND commit MATCHES "^[0-9a-f]+$")
      set(CC_GIT_COMMIT "${commit}")
      execute_process(COMMAND "${CC_GIT}" -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
        OUTPUT_VARIABLE changes RESULT_VARIABLE rc ERROR_QUIET)
      if(rc EQUAL 0)
        if(changes STREQUAL "")
          set(CC_GIT_MODIFIED no)
        else()
          set(CC_GIT_MODIFIED yes)
        endif()
      endif()
    endif()
  endif()
endif()
configure_file("${INPUT}" "${OUTPUT}" @ONLY)
