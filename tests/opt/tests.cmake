pg_add_test(opt_test
  ${CMAKE_CURRENT_LIST_DIR}/thread_pool_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/pso_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/genetic_test.cc)
