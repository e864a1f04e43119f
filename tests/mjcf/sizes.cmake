# cmake -DSWARM=<swarm_flight> -DHUNT=<hunt> -DTESTSPEED=<mujoco-testspeed>
#       -DDIR=<scratch> -P sizes.cmake
# --write-mjcf off the defaults: N-drone swarms and hunts load in MuJoCo's
# stock tool with 6 degrees of freedom per drone (a free joint each; the
# hunt adds its target drone).
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
function(check name dof)
  execute_process(COMMAND ${ARGN} --quiet --write-mjcf ${DIR}/${name}.xml
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit ${rc}: ${err}")
  endif()
  execute_process(COMMAND ${TESTSPEED} ${DIR}/${name}.xml 100 1 0.01
                  OUTPUT_VARIABLE out ERROR_VARIABLE out2)
  if(NOT out MATCHES "Degrees of freedom *: *${dof}\n" OR out MATCHES "Error"
     OR out2 MATCHES "Error")
    message(FATAL_ERROR "${name}: expected ${dof} degrees of freedom: "
            "${out}${out2}")
  endif()
endfunction()
check(swarm1 6 ${SWARM} --set swarm.n=1)
check(swarm7_grid 42 ${SWARM} --set swarm.n=7 --set formation.pattern=grid)
check(swarm16 96 ${SWARM} --set swarm.n=16 --no-video)
check(hunt6 42 ${HUNT} --set hunt.hunters=6)
check(hunt12 78 ${HUNT} --set hunt.hunters=12 --no-video)
file(REMOVE_RECURSE ${DIR})
