# Python bindings: the package `playground` (python/playground/) with its
# compiled part `playground._core` (pybind11 and numpy from Debian, see
# tools/setup.sh). Built into <build>/python; use it with
# PYTHONPATH=<build>/python. Skipped, with a message, without pybind11.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter: the one tools/setup.sh gives numpy and pytest
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: no Python bindings")
  return()
endif()

# The project's static libraries are not position independent, so the
# module compiles what it needs once more with PIC: the simulation, linear
# systems (the fl_lqr entry's Riccati solve) and the Crazyflie (without the
# identification, metrics and test-stand files, which need Ceres and plots).
set(PG_CORE_SOURCES "")
include(${PROJECT_SOURCE_DIR}/src/sim/sources.cmake)
include(${PROJECT_SOURCE_DIR}/src/linsys/sources.cmake)
set(PG_CONTROLLER_SOURCES "")
include(${PROJECT_SOURCE_DIR}/controllers/crazyflie/sources.cmake)
list(FILTER PG_CONTROLLER_SOURCES EXCLUDE REGEX
     "/(identify|swarm_metrics|test_stand|param_blocks|engine_params)\\.cc$")
list(APPEND PG_CONTROLLER_SOURCES
  ${PROJECT_SOURCE_DIR}/controllers/fl_lqr/fl_lqr.cc
  ${PROJECT_SOURCE_DIR}/controllers/fl_lqr/seed_quad.cc
  ${PROJECT_SOURCE_DIR}/controllers/fl_lqr/closed_loop.cc
  ${PROJECT_SOURCE_DIR}/controllers/fl_lqr/crazyflie_fl_lqr.cc)
add_library(playground_pic OBJECT ${PG_CORE_SOURCES} ${PG_CONTROLLER_SOURCES})
set_target_properties(playground_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(playground_pic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(playground_pic PUBLIC mujoco::mujoco Eigen3::Eigen
                      Threads::Threads)
# what the libraries give their own copies: their interface and the
# per-file definitions set in their folders (e.g. model.cc's model folder)
foreach(lib pg_sim pg_linsys pg_controllers)
  target_compile_definitions(playground_pic PRIVATE
    $<TARGET_PROPERTY:${lib},INTERFACE_COMPILE_DEFINITIONS>)
  target_include_directories(playground_pic PRIVATE
    $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()
foreach(src ${PG_CORE_SOURCES} ${PG_CONTROLLER_SOURCES})
  foreach(dir ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/controllers)
    get_source_file_property(defs ${src} DIRECTORY ${dir} COMPILE_DEFINITIONS)
    if(defs)
      set_property(SOURCE ${src} APPEND PROPERTY COMPILE_DEFINITIONS ${defs})
    endif()
  endforeach()
endforeach()

set(PG_PY_DIR ${CMAKE_BINARY_DIR}/python/playground)
pybind11_add_module(playground_core MODULE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/module.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bind_cflib.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/handles.cc)
target_link_libraries(playground_core PRIVATE playground_pic)
target_compile_options(playground_core PRIVATE ${PG_WARNINGS})
set_target_properties(playground_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PG_PY_DIR})
# the pure-Python part beside it
add_custom_command(TARGET playground_core POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different
          ${CMAKE_CURRENT_SOURCE_DIR}/playground/__init__.py
          ${PG_PY_DIR}/__init__.py)

# the C++ baseline of bench/bench_python.py (the project's static libraries)
add_executable(bench_python_loop ${PROJECT_SOURCE_DIR}/bench/python_loop.cc)
target_compile_options(bench_python_loop PRIVATE ${PG_WARNINGS})
target_link_libraries(bench_python_loop PRIVATE pg_controllers pg_core)
set_target_properties(bench_python_loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/bench)

# tests: pytest (python/tests) and a short run of every example, when the
# interpreter has numpy and pytest (python3-numpy, python3-pytest)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy, pytest"
                RESULT_VARIABLE pg_py_ok OUTPUT_QUIET ERROR_QUIET)
if(NOT pg_py_ok EQUAL 0)
  message(STATUS "${Python_EXECUTABLE} lacks numpy or pytest: no Python tests")
  return()
endif()
set(PG_PY_ENV PYTHONPATH=${CMAKE_BINARY_DIR}/python)
add_test(NAME python.pytest
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set(PG_PY_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/python)
add_test(NAME python.example.hover_and_land
         COMMAND ${Python_EXECUTABLE} ${PG_PY_EXAMPLES}/hover_and_land.py
                 --hover 1)
add_test(NAME python.example.square_flight
         COMMAND ${Python_EXECUTABLE} ${PG_PY_EXAMPLES}/square_flight.py
                 --drones 2 --hold 1)
add_test(NAME python.example.montecarlo_hunts
         COMMAND ${Python_EXECUTABLE} ${PG_PY_EXAMPLES}/montecarlo_hunts.py
                 --runs 2 --threads 2 --duration 1.5
                 --out ${CMAKE_BINARY_DIR}/python_hunts)
foreach(t python.pytest python.example.hover_and_land
        python.example.square_flight python.example.montecarlo_hunts)
  set_tests_properties(${t} PROPERTIES ENVIRONMENT "${PG_PY_ENV}"
                       LABELS python TIMEOUT 120)
endforeach()
