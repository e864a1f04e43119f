pg_add_test(arm_test
  ${CMAKE_CURRENT_LIST_DIR}/control_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/hit_planner_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/kinematics_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/mjcf_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/paddle_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/reference_test.cc)

# seed 004's LPV design: model, PCA, LMIs, controller
pg_add_test(lpv_test
  ${CMAKE_CURRENT_LIST_DIR}/lpv_model_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_synthesis_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_controller_test.cc)
