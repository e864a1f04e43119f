# cmake -DBUILD=<build folder> -DPREFIX=<staging prefix> -P stage_install.cmake
# A fresh install of BUILD into PREFIX (what a user's `cmake --install` does).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
                OUTPUT_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} --prefix ${PREFIX} failed")
endif()
foreach(f lib/cmake/MujocoPlayground/MujocoPlaygroundConfig.cmake
          share/mujoco_playground/mjcf/crazyflie2.xml bin/swarm_flight
          include/mujoco_playground/src/sim/simulation.h)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
