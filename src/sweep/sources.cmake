# mpi_backend.cc is built apart (pg_sweep_mpi, src/CMakeLists.txt)
list(APPEND PG_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/engine.cc
  ${CMAKE_CURRENT_LIST_DIR}/optimise.cc
  ${CMAKE_CURRENT_LIST_DIR}/plan.cc
  ${CMAKE_CURRENT_LIST_DIR}/points.cc
  ${CMAKE_CURRENT_LIST_DIR}/slurm.cc
  ${CMAKE_CURRENT_LIST_DIR}/spec.cc
  ${CMAKE_CURRENT_LIST_DIR}/summary.cc
  ${CMAKE_CURRENT_LIST_DIR}/sweep_folder.cc
  ${CMAKE_CURRENT_LIST_DIR}/sweep_page.cc)
