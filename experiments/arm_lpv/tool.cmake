# arm_lpv: seed 004's LPV design study (docs/LPV.md). Writes a run folder;
# registered beside the experiments like the tools (no video, so no smoke
# or hostile run of its own).
add_library(pg_arm_lpv STATIC ${CMAKE_CURRENT_LIST_DIR}/study.cc)
target_compile_options(pg_arm_lpv PRIVATE ${PG_WARNINGS})
target_link_libraries(pg_arm_lpv PUBLIC pg_controllers pg_core)

add_executable(arm_lpv ${CMAKE_CURRENT_LIST_DIR}/main.cc)
target_compile_options(arm_lpv PRIVATE ${PG_WARNINGS})
target_link_libraries(arm_lpv PRIVATE pg_arm_lpv)
