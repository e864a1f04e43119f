# A project outside the playground that uses its installed package: the
# ctest fixture in tests.cmake installs the build into a staging prefix and
# builds this folder against it (CMAKE_PREFIX_PATH=<prefix>).
cmake_minimum_required(VERSION 3.25)
project(playground_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(MujocoPlayground 0.1 REQUIRED)
add_executable(swarm_hover swarm_hover.cc)
target_link_libraries(swarm_hover PRIVATE MujocoPlayground::controllers)
