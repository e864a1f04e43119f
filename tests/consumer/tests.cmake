# The package as another project sees it: `cmake --install` of this build
# into a staging prefix (fixture pg_staged_install), then tests/consumer
# configured, built against that prefix and run (a 4-drone hover). Needs the
# whole build (the install copies every experiment binary).
set(pg_stage ${PROJECT_BINARY_DIR}/consumer/stage)
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -DPREFIX=${pg_stage}
                 -P ${CMAKE_CURRENT_LIST_DIR}/stage_install.cmake)
set_tests_properties(package.install PROPERTIES
                     FIXTURES_SETUP pg_staged_install LABELS package)
set(pg_consumer_options -DCMAKE_PREFIX_PATH=${pg_stage}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND pg_consumer_options
       -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME package.consumer
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                 ${CMAKE_CURRENT_LIST_DIR} ${PROJECT_BINARY_DIR}/consumer/build
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options ${pg_consumer_options}
                 --test-command swarm_hover)
set_tests_properties(package.consumer PROPERTIES
                     FIXTURES_REQUIRED pg_staged_install LABELS package
                     TIMEOUT 300)
add_test(NAME package.installed_models
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${pg_stage}
                 -P ${CMAKE_CURRENT_LIST_DIR}/installed_models.cmake)
set_tests_properties(package.installed_models PROPERTIES
                     FIXTURES_REQUIRED pg_staged_install LABELS package)
