# Run at every build (cmake -P): writes OUT with the source tree's git revision and whether it
# had uncommitted changes, touching the file only when that changed, so every run.json names
# the code that produced it without forcing rebuilds.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse HEAD
                OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rev)
  set(rev "unknown")
endif()
if(changes)
  set(dirty true)
else()
  set(dirty false)
endif()
file(WRITE ${OUT}.new "#pragma once\n#define LIDARMESH_GIT_REVISION \"${rev}\"\n#define LIDARMESH_GIT_DIRTY ${dirty}\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.new ${OUT})
file(REMOVE ${OUT}.new)
