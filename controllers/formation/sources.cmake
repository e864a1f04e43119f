list(APPEND PG_CONTROLLER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/accel_agents.cc
  ${CMAKE_CURRENT_LIST_DIR}/agents.cc
  ${CMAKE_CURRENT_LIST_DIR}/bearing.cc
  ${CMAKE_CURRENT_LIST_DIR}/bearing_law.cc
  ${CMAKE_CURRENT_LIST_DIR}/containment.cc
  ${CMAKE_CURRENT_LIST_DIR}/containment_plan.cc
  ${CMAKE_CURRENT_LIST_DIR}/double_integrator.cc
  ${CMAKE_CURRENT_LIST_DIR}/formation_host.cc
  ${CMAKE_CURRENT_LIST_DIR}/graph.cc
  ${CMAKE_CURRENT_LIST_DIR}/henneberg.cc
  ${CMAKE_CURRENT_LIST_DIR}/shapes.cc)
