cmake_minimum_required(VERSION 3.25)
project(mujoco_playground VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# tests and benchmarks (and GTest, Google Benchmark) only where wanted: on
# by default in this project's own build, off when another project adds it
# with add_subdirectory
option(PG_BUILD_TESTS "build the tests (needs GTest)" ${PROJECT_IS_TOP_LEVEL})
option(PG_BUILD_BENCH "build the benchmarks (needs Google Benchmark)"
       ${PROJECT_IS_TOP_LEVEL})

# every dependency is a Debian 12 package installed by tools/setup.sh
find_package(mujoco 2.2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(Ceres 2.1 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
if(PG_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(PG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# GL backends are loaded at run time (src/render/gl_context.cc); only headers here
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(EGL egl)
# h.264/mp4 encoding with a chosen x264 preset (src/render/h264_writer.cc)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

set(PG_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# sanitizer builds (tools/sanitize.sh: address,undefined; tools/tsan.sh:
# thread), in a build folder of their own
set(PG_SANITIZE "" CACHE STRING "-fsanitize= list for the whole build")
if(PG_SANITIZE)
  add_compile_options(-fsanitize=${PG_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PG_SANITIZE})
endif()

# the project's model files, found by programs through $PG_MJCF_DIR or
# ../share/mujoco_playground/mjcf beside the executable (src/sim/model.h):
# in the build tree a link to the source's mjcf/, in an install a copy
set(PG_DATA_SUBDIR mujoco_playground)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/${PG_DATA_SUBDIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/mjcf
     ${PROJECT_BINARY_DIR}/share/${PG_DATA_SUBDIR}/mjcf SYMBOLIC)

if(PG_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(src)
add_subdirectory(controllers)
add_subdirectory(cameras)
add_subdirectory(experiments)
if(PG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# install(), the exported MujocoPlayground package and its ALIAS targets
include(cmake/package.cmake)
# Python bindings (skipped without pybind11)
add_subdirectory(python)
