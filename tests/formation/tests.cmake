pg_add_test(formation_test
  ${CMAKE_CURRENT_LIST_DIR}/bearing_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/bearing_law_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/containment_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/containment_plan_test.cc)
