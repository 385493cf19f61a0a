# Script mode (cmake -P), run at every build by the granhydro_git_commit target (CMakeLists.txt):
# writes OUTPUT with the commit of SOURCE_DIR's HEAD, "-dirty" when tracked files differ from it, or
# "unknown" outside a git checkout. The file is rewritten only when its text changes, so a build at
# an unchanged commit recompiles nothing; a binary built after a commit names that commit, not the
# one its build folder was configured at.
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    set(commit "${head}")
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(rc EQUAL 0 AND NOT changes STREQUAL "")
      set(commit "${head}-dirty")
    endif()
  endif()
endif()
set(text "#pragma once\n// Written by cmake/git_commit.cmake at every build.\n#define GRANHYDRO_GIT_COMMIT \"${commit}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
