# Writes OUTPUT, a header defining RBC_CODE_VERSION: `git describe --always --dirty` of SOURCE
# ("unknown" outside a git checkout). Run at every build; the header is rewritten only when the
# version changes, so that what includes it is recompiled only then.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE}
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0 OR version STREQUAL "")
  set(version "unknown")
endif()
set(content "#define RBC_CODE_VERSION \"${version}\"\n")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
