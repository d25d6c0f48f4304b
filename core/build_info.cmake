# Run at every build (cmake -P): writes build_info.cpp only when the commit changed, so provenance
# attributes name the commit actually built without forcing a rebuild each time.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE WALLFORCE_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE git_result ERROR_QUIET)
if(NOT git_result EQUAL 0)
  set(WALLFORCE_GIT_COMMIT "unknown")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE git_dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_dirty)
    set(WALLFORCE_GIT_COMMIT "${WALLFORCE_GIT_COMMIT}+dirty")
  endif()
endif()
configure_file("${SOURCE_DIR}/core/build_info.cpp.in" "${OUTPUT}.new" @ONLY)
file(COPY_FILE "${OUTPUT}.new" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.new")
