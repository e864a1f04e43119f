# Benchmarks: speed as ratios against a baseline measured in the same run.
# Figures go to docs/PERFORMANCE.md; none of this runs in the test suite.
function(pg_add_bench name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${PG_WARNINGS})
  target_link_libraries(${name} PRIVATE pg_cameras pg_controllers pg_core
                        benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_BINARY_DIR}/bench)
endfunction()

pg_add_bench(bench_sim_loop sim_loop_bench.cc)
pg_add_bench(bench_video video_bench.cc)
pg_add_bench(bench_crazyflie crazyflie_bench.cc)
include(vision.cmake OPTIONAL)
pg_add_bench(bench_hunt hunt_bench.cc)
target_link_libraries(bench_hunt PRIVATE pg_hunt)
pg_add_bench(bench_opt opt_bench.cc)
pg_add_bench(bench_lpv lpv_bench.cc)
pg_add_bench(bench_formation formation_bench.cc)
target_link_libraries(bench_formation PRIVATE pg_formation)
# peak RSS of every experiment at two run lengths (a driver, not a
# Google Benchmark): bench_memory build/bin
add_executable(bench_memory memory_bench.cc)
target_compile_options(bench_memory PRIVATE ${PG_WARNINGS})
set_target_properties(bench_memory PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/bench)
pg_add_bench(bench_payload payload_bench.cc)
target_link_libraries(bench_payload PRIVATE pg_payload)
# the sweep engine: 64 short runs direct vs sweep -j 1 vs -j 2 (a driver):
# bench_sweep build/bin <scratch folder>
add_executable(bench_sweep sweep_bench.cc)
target_compile_options(bench_sweep PRIVATE ${PG_WARNINGS})
target_link_libraries(bench_sweep PRIVATE pg_io)
set_target_properties(bench_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/bench)
