add_library(pg_hunt STATIC
  ${CMAKE_CURRENT_LIST_DIR}/hunt_setup.cc
  ${CMAKE_CURRENT_LIST_DIR}/hunt_studies.cc
  ${CMAKE_CURRENT_LIST_DIR}/hunt_world.cc)
target_compile_options(pg_hunt PRIVATE ${PG_WARNINGS})
target_link_libraries(pg_hunt PUBLIC pg_controllers pg_core)

add_executable(hunt ${CMAKE_CURRENT_LIST_DIR}/main.cc)
target_link_libraries(hunt PRIVATE pg_hunt pg_cameras pg_controllers pg_core)
set(PG_SMOKE_ARGS_hunt --duration 4 CACHE INTERNAL "")
