# cmake -DSOURCE_DIR=<tree> -DOUTPUT=<file> -P revision.cmake
# Writes the git revision of SOURCE_DIR (12 hex digits, "-dirty" when tracked files differ
# from HEAD, "unknown" outside git) into OUTPUT as shake::git_revision(). Run at every build
# of `shake`, so a run manifest names the code that made it; the file is rewritten only when
# the revision changes, so an unchanged tree does not relink.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  set(rev "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY ${SOURCE_DIR}
                  RESULT_VARIABLE dirty OUTPUT_QUIET ERROR_QUIET)
  if(dirty EQUAL 1)
    string(APPEND rev "-dirty")
  endif()
endif()
set(content "namespace shake { const char* git_revision() { return \"${rev}\"; } }\n")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
