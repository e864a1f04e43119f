pg_add_test(sim_test
  ${CMAKE_CURRENT_LIST_DIR}/controller_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/divergence_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/model_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/model_writer_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/plant_state_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/random_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/run_loop_test.cc)
