list(APPEND PG_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/callbacks.cc
  ${CMAKE_CURRENT_LIST_DIR}/fault_injection.cc
  ${CMAKE_CURRENT_LIST_DIR}/free_body.cc
  ${CMAKE_CURRENT_LIST_DIR}/model.cc
  ${CMAKE_CURRENT_LIST_DIR}/model_writer.cc
  ${CMAKE_CURRENT_LIST_DIR}/random.cc
  ${CMAKE_CURRENT_LIST_DIR}/simulation.cc
  ${CMAKE_CURRENT_LIST_DIR}/step_pool.cc)
