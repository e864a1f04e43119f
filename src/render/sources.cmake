list(APPEND PG_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/frames.cc
  ${CMAKE_CURRENT_LIST_DIR}/gl_context.cc
  ${CMAKE_CURRENT_LIST_DIR}/h264_writer.cc
  ${CMAKE_CURRENT_LIST_DIR}/recorder.cc
  ${CMAKE_CURRENT_LIST_DIR}/renderer.cc
  ${CMAKE_CURRENT_LIST_DIR}/scene_decor.cc
  ${CMAKE_CURRENT_LIST_DIR}/video_encoder.cc)
