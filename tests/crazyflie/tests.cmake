pg_add_test(crazyflie_test
  ${CMAKE_CURRENT_LIST_DIR}/aero_flight_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/aero_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/cascade_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/commander_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/downwash_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/flight_controller_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/hover_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/identify_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/lean_plant_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/mixer_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/mjcf_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/onboard_commander_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/pid_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/radio_link_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/swarm_builder_test.cc)

# the cascade against the real firmware's traces, and the replay binary
pg_add_test(firmware_trace_test
  ${CMAKE_CURRENT_LIST_DIR}/firmware_trace_test.cc)
target_link_libraries(firmware_trace_test PRIVATE pg_cf_firmware_replay)
target_compile_definitions(firmware_trace_test PRIVATE
  PG_FIRMWARE_TRACES="${CMAKE_CURRENT_LIST_DIR}/../data/firmware_traces"
  PG_REPLAY_BIN="$<TARGET_FILE:cf_firmware_replay>")
add_dependencies(firmware_trace_test cf_firmware_replay)

# cflib's host API on the firmware's commander (priorities, watchdog,
# high-level commander) and flights written as Bitcraze's examples
pg_add_test(cflib_test
  ${CMAKE_CURRENT_LIST_DIR}/cflib_commander_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/cflib_flight_test.cc)

# the partitioned swarm engine against the single world
pg_add_test(partitioned_swarm_test
  ${CMAKE_CURRENT_LIST_DIR}/partitioned_swarm_test.cc)

# swarm_flight with 256 drones on the partitioned engine starts and flies
# (short, no video; metrics.json says completed)
if(TARGET swarm_flight)
  add_test(NAME swarm_flight.partitioned_256
           COMMAND swarm_flight --quiet --no-video --overwrite --duration 0.3
                   --set swarm.n=256 --set swarm.engine=partitioned
                   --out ${CMAKE_BINARY_DIR}/test_runs/swarm_flight_256)
  set_tests_properties(swarm_flight.partitioned_256 PROPERTIES LABELS unit
                       TIMEOUT 120)
endif()
