# pg_controllers: controllers and force models that attach to a Simulation.
# Each family lists its files in <family>/sources.cmake.
set(PG_CONTROLLER_SOURCES "")
foreach(family ball crazyflie hunting arm fl_lqr formation payload)
  include(${family}/sources.cmake)
endforeach()
add_library(pg_controllers STATIC ${PG_CONTROLLER_SOURCES})
target_compile_options(pg_controllers PRIVATE ${PG_WARNINGS})
target_link_libraries(pg_controllers PUBLIC pg_core)
