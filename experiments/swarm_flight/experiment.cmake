add_library(pg_swarm_flight STATIC
  ${CMAKE_CURRENT_LIST_DIR}/swarm.cc)
target_compile_options(pg_swarm_flight PRIVATE ${PG_WARNINGS})
target_link_libraries(pg_swarm_flight PUBLIC pg_controllers)

add_executable(swarm_flight ${CMAKE_CURRENT_LIST_DIR}/main.cc)
target_link_libraries(swarm_flight PRIVATE pg_swarm_flight pg_cameras pg_controllers pg_core)
set(PG_SMOKE_ARGS_swarm_flight --duration 1.5 CACHE INTERNAL "")
