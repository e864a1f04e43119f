# One static library per module, so that a program can link what it uses:
# pg_linsys (Eigen only) or pg_fit (Ceres) without MuJoCo's renderer,
# OpenCV or FFmpeg. pg_core aggregates them for the rest of the project.
# Each module lists its files in its sources.cmake (into PG_CORE_SOURCES,
# collected per module below).
#
#   pg_sim     simulation, callbacks, models, random streams   MuJoCo
#   pg_io      command line, parameters, run folders, plots    pg_sim, CLI11, toml++, json
#   pg_render  offscreen rendering, video                       pg_sim, pg_io, OpenCV, FFmpeg
#   pg_linsys  linear systems                                   Eigen
#   pg_opt     PSO, genetic algorithm, parallel rollouts        Eigen, threads
#   pg_fit     residuals, estimation, noise                     pg_sim, Ceres
#   pg_lmi     LMI blocks solved with SDPA, checked after       Eigen, SDPA
#   pg_run     the run loop: time, Ctrl-C, logs, video          pg_sim, pg_io, pg_render
#   pg_sweep   sweep specs, plans, local/Slurm engine, optimiser  pg_io, pg_opt
#              (pg_sweep_mpi: the MPI backend, when OpenMPI is found)
function(pg_module module)
  set(PG_CORE_SOURCES "")
  include(${module}/sources.cmake)
  add_library(pg_${module} STATIC ${PG_CORE_SOURCES})
  target_include_directories(pg_${module} PUBLIC
                             $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_compile_options(pg_${module} PRIVATE ${PG_WARNINGS})
  target_link_libraries(pg_${module} PUBLIC ${ARGN})
endfunction()

pg_module(sim mujoco::mujoco Threads::Threads)
pg_module(io pg_sim CLI11::CLI11 tomlplusplus::tomlplusplus
          nlohmann_json::nlohmann_json)
pg_module(render pg_sim pg_io ${OpenCV_LIBS} PkgConfig::LIBAV Threads::Threads
          ${CMAKE_DL_LIBS})
target_include_directories(pg_render SYSTEM PUBLIC ${OSMESA_INCLUDE_DIRS}
                           ${EGL_INCLUDE_DIRS})
pg_module(linsys Eigen3::Eigen)
pg_module(opt Eigen3::Eigen Threads::Threads)
pg_module(fit pg_sim Ceres::ceres Eigen3::Eigen)
# SDPA (libsdpa-dev) is a static library over MUMPS (sequential), LAPACK, BLAS
find_library(PG_SDPA_LIB sdpa REQUIRED)
find_library(PG_DMUMPS_LIB dmumps_seq REQUIRED)
find_library(PG_MUMPS_COMMON_LIB mumps_common_seq REQUIRED)
find_library(PG_PORD_LIB pord_seq REQUIRED)
find_package(LAPACK REQUIRED)
pg_module(lmi Eigen3::Eigen ${PG_SDPA_LIB} ${PG_DMUMPS_LIB}
          ${PG_MUMPS_COMMON_LIB} ${PG_PORD_LIB} ${LAPACK_LIBRARIES})
pg_module(run pg_sim pg_io pg_render)
pg_module(sweep pg_io pg_opt)
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  add_library(pg_sweep_mpi STATIC sweep/mpi_backend.cc)
  target_compile_options(pg_sweep_mpi PRIVATE ${PG_WARNINGS})
  target_link_libraries(pg_sweep_mpi PUBLIC pg_sweep MPI::MPI_C)
  # the C API only (OpenMPI's mpi.h otherwise pulls in its C++ bindings)
  target_compile_definitions(pg_sweep_mpi PRIVATE OMPI_SKIP_MPICXX=1
                             MPICH_SKIP_MPICXX=1)
endif()

add_library(pg_core INTERFACE)
target_link_libraries(pg_core INTERFACE pg_sim pg_io pg_render pg_linsys
                      pg_fit pg_run pg_opt pg_lmi)
