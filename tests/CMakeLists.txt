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

# Sanitizer builds run the programs several times slower (ASan + UBSan
# measured 3-5x on the experiments): the end-to-end checks' time limits, and
# the deadlines inside failure_check / hostile_check (PG_TEST_TIME_SCALE in
# their environment), scale with the build instead of failing on speed.
if(PG_SANITIZE)
  set(PG_TEST_TIME_SCALE 5)
else()
  set(PG_TEST_TIME_SCALE 1)
endif()
function(pg_set_time_limit test seconds)
  math(EXPR limit "${seconds} * ${PG_TEST_TIME_SCALE}")
  set_tests_properties(${test} PROPERTIES TIMEOUT ${limit}
                       ENVIRONMENT PG_TEST_TIME_SCALE=${PG_TEST_TIME_SCALE})
endfunction()

# each area lists its tests in its own tests.cmake
foreach(area sim io render physics linsys crazyflie swarm fit hunting hunt vision arm pingpong formation experiments hostile opt fl_lqr payload sweep mjcf consumer)
  include(${area}/tests.cmake)
endforeach()
