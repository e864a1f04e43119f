include(GoogleTest)

# pg_add_test(<name> <sources...>): one GoogleTest binary linked against the
# whole stack, its cases registered with CTest one by one.
function(pg_add_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${PG_WARNINGS})
  target_link_libraries(${name} PRIVATE pg_cameras pg_controllers pg_core
                        GTest::gtest GTest::gmock GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit)
endfunction()

# each area lists its tests in its own tests.cmake
foreach(area sim io render physics linsys crazyflie swarm fit hunting hunt vision arm pingpong formation experiments hostile opt fl_lqr payload)
  include(${area}/tests.cmake)
endforeach()
