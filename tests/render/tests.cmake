pg_add_test(render_test
  ${CMAKE_CURRENT_LIST_DIR}/renderer_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/video_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/run_video_test.cc)
pg_add_test(render_egl_test ${CMAKE_CURRENT_LIST_DIR}/egl_test.cc)
