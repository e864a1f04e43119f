pg_add_test(swarm_test ${CMAKE_CURRENT_LIST_DIR}/swarm_flight_test.cc
            ${CMAKE_CURRENT_LIST_DIR}/swarm_metrics_test.cc)
target_link_libraries(swarm_test PRIVATE pg_swarm_flight)
