# AEROWRENCH_GIT_COMMIT: the commit checked out in the source tree ("<hash>-dirty" when tracked
# files differ from it), or "unknown" outside a git checkout or without git. The build
# re-configures when HEAD or the branch it names moves, so a new commit is seen at the next
# build; an edit after configuring is not (the -dirty flag is as of the last configure).
set(AEROWRENCH_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse HEAD
                  OUTPUT_VARIABLE commit RESULT_VARIABLE commit_rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(commit_rc EQUAL 0 AND commit MATCHES "^[0-9a-f]+$")
    set(AEROWRENCH_GIT_COMMIT ${commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} status --porcelain
                            --untracked-files=no
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT changes STREQUAL "")
      string(APPEND AEROWRENCH_GIT_COMMIT "-dirty")
    endif()
    # HEAD, the branch file it points to, and packed-refs (where a branch may live instead).
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse
                            --symbolic-full-name HEAD
                    OUTPUT_VARIABLE branch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    foreach(name HEAD ${branch} packed-refs)
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --git-path
                              ${name}
                      OUTPUT_VARIABLE git_path OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      if(NOT IS_ABSOLUTE "${git_path}")
        set(git_path ${PROJECT_SOURCE_DIR}/${git_path})
      endif()
      if(EXISTS "${git_path}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${git_path}")
      endif()
    endforeach()
  endif()
endif()
