list(APPEND PG_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/polynomial.cc
  ${CMAKE_CURRENT_LIST_DIR}/transfer_function.cc
  ${CMAKE_CURRENT_LIST_DIR}/state_space.cc
  ${CMAKE_CURRENT_LIST_DIR}/discretize.cc
  ${CMAKE_CURRENT_LIST_DIR}/balance.cc
  ${CMAKE_CURRENT_LIST_DIR}/riccati.cc
  ${CMAKE_CURRENT_LIST_DIR}/step_metrics.cc
  ${CMAKE_CURRENT_LIST_DIR}/step_stream.cc
  ${CMAKE_CURRENT_LIST_DIR}/attitude_chain.cc)
