pg_add_test(sweep_test ${CMAKE_CURRENT_LIST_DIR}/sweep_test.cc)
target_link_libraries(sweep_test PRIVATE pg_sweep)
# the sweep binary end to end (local, resume, Slurm slices, MPI when found)
add_test(NAME sweep.end_to_end
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/sweep_check.sh
                 ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/sweep_check
                 ${CMAKE_CURRENT_LIST_DIR}/ball_throw_spec.toml
                 ${CMAKE_CURRENT_LIST_DIR}/optimise_spec.toml)
set_tests_properties(sweep.end_to_end PROPERTIES LABELS smoke TIMEOUT 900
                     PASS_REGULAR_EXPRESSION "sweep check: 0 failures")
# the report pages in headless Chromium (skips where it is not installed)
add_test(NAME sweep.report_pages_in_browser
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/browser_check.sh
                 ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/browser_check
                 ${CMAKE_CURRENT_LIST_DIR}/ball_throw_spec.toml)
set_tests_properties(sweep.report_pages_in_browser PROPERTIES LABELS smoke
                     TIMEOUT 600 PASS_REGULAR_EXPRESSION
                     "browser check: (0 failures|skipped)")
# every shipped spec (experiments/*/sweeps, experiments/sweep/examples)
# passes its experiment's own checks
add_test(NAME sweep.shipped_specs
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/specs_check.sh
                 ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.shipped_specs PROPERTIES LABELS smoke TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "specs check: [0-9]+ specs, 0 failures")
