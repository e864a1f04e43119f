list(APPEND PG_CONTROLLER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/arm_model.cc
  ${CMAKE_CURRENT_LIST_DIR}/box_least_squares.cc
  ${CMAKE_CURRENT_LIST_DIR}/computed_torque.cc
  ${CMAKE_CURRENT_LIST_DIR}/dynamics.cc
  ${CMAKE_CURRENT_LIST_DIR}/hit_planner.cc
  ${CMAKE_CURRENT_LIST_DIR}/joint_controller.cc
  ${CMAKE_CURRENT_LIST_DIR}/kinematics.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_checks.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_controller.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_eval.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_model.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_pca.cc
  ${CMAKE_CURRENT_LIST_DIR}/lpv_synthesis.cc
  ${CMAKE_CURRENT_LIST_DIR}/pd_controller.cc
  ${CMAKE_CURRENT_LIST_DIR}/reference.cc
  ${CMAKE_CURRENT_LIST_DIR}/tracking_metrics.cc)
