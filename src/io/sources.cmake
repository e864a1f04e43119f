list(APPEND PG_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cc
  ${CMAKE_CURRENT_LIST_DIR}/child_process.cc
  ${CMAKE_CURRENT_LIST_DIR}/csv_log.cc
  ${CMAKE_CURRENT_LIST_DIR}/experiment.cc
  ${CMAKE_CURRENT_LIST_DIR}/interrupt.cc
  ${CMAKE_CURRENT_LIST_DIR}/param_binding.cc
  ${CMAKE_CURRENT_LIST_DIR}/params.cc
  ${CMAKE_CURRENT_LIST_DIR}/plot.cc
  ${CMAKE_CURRENT_LIST_DIR}/progress.cc
  ${CMAKE_CURRENT_LIST_DIR}/provenance.cc
  ${CMAKE_CURRENT_LIST_DIR}/report_html.cc
  ${CMAKE_CURRENT_LIST_DIR}/run_folder.cc
  ${CMAKE_CURRENT_LIST_DIR}/shared_params.cc
  ${CMAKE_CURRENT_LIST_DIR}/toml_file.cc
  ${CMAKE_CURRENT_LIST_DIR}/trace.cc
  ${CMAKE_CURRENT_LIST_DIR}/write_mjcf.cc
  ${PROJECT_BINARY_DIR}/generated/pg_version.cc)

# The git commit, read once at configure time into one generated file. CMake
# re-configures when HEAD or the branch it points at moves, so the commit in
# metrics.json follows the checkout without a compile definition on every
# file.
set(PG_GIT_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE pg_head OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE pg_git_rc ERROR_QUIET)
  if(pg_git_rc EQUAL 0 AND pg_head MATCHES "^[0-9a-f]+$")
    set(PG_GIT_COMMIT ${pg_head})
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE pg_git_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --symbolic-full-name HEAD
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE pg_ref OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-common-dir
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE pg_common_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    foreach(f "${pg_git_dir}/HEAD" "${pg_common_dir}/${pg_ref}"
              "${pg_common_dir}/packed-refs")
      if(EXISTS "${f}" AND NOT IS_DIRECTORY "${f}")
        set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY
                     CMAKE_CONFIGURE_DEPENDS "${f}")
      endif()
    endforeach()
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.cc.in
               ${PROJECT_BINARY_DIR}/generated/pg_version.cc @ONLY)
