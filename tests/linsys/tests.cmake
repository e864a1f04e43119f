pg_add_test(linsys_test
  ${CMAKE_CURRENT_LIST_DIR}/transfer_function_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/state_space_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/balance_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/riccati_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/step_metrics_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/step_stream_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/attitude_chain_test.cc)

# pg_linsys and pg_fit on their own: a program linked with only one of them
# builds, runs, and loads neither OpenCV, FFmpeg nor a GL library (and
# pg_linsys not MuJoCo either)
set(pg_render_libs "opencv|libav|libswscale|OSMesa|libEGL|libGL")
foreach(module linsys fit)
  add_executable(${module}_standalone
                 ${CMAKE_CURRENT_LIST_DIR}/../${module}/standalone_main.cc)
  target_link_libraries(${module}_standalone PRIVATE pg_${module})
  set_target_properties(${module}_standalone PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${module}.standalone COMMAND ${module}_standalone)
  set_tests_properties(${module}.standalone PROPERTIES LABELS unit)
endforeach()
add_test(NAME linsys.standalone_libraries
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:linsys_standalone>
                 "-DFORBIDDEN=${pg_render_libs}|mujoco"
                 -P ${CMAKE_CURRENT_LIST_DIR}/check_libraries.cmake)
add_test(NAME fit.standalone_libraries
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fit_standalone>
                 "-DFORBIDDEN=${pg_render_libs}"
                 -P ${CMAKE_CURRENT_LIST_DIR}/check_libraries.cmake)
set_tests_properties(linsys.standalone_libraries fit.standalone_libraries
                     PROPERTIES LABELS unit)
