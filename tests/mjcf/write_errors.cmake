# cmake -DEXE=<swarm_flight> -DNO_MODEL=<fl_lqr_pso> -DDIR=<scratch> -P ...
# --write-mjcf refuses what a run refuses, before anything is written: exit
# 2, a message naming the path or key, and no file; a write leaves only the
# model (no run folder).
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})

# expect(<name> <stderr regex> <command...>): exit 2, message, no out.xml
function(expect name regex)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${DIR}
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${name}: exit ${rc}, expected 2 (${err})")
  endif()
  if(NOT err MATCHES "${regex}")
    message(FATAL_ERROR "${name}: message '${err}' does not match '${regex}'")
  endif()
  file(GLOB left RELATIVE ${DIR} ${DIR}/* ${DIR}/.*)
  list(REMOVE_ITEM left a_folder)
  if(left)
    message(FATAL_ERROR "${name}: left ${left}")
  endif()
endfunction()

file(MAKE_DIRECTORY ${DIR}/a_folder)
expect(missing_folder "no_such/out.xml': folder 'no_such' does not exist"
       ${EXE} --write-mjcf no_such/out.xml)
expect(a_folder "'a_folder': is a folder"
       ${EXE} --write-mjcf a_folder)
string(REPEAT "m" 5000 long)
expect(long_name "${long}" ${EXE} --write-mjcf ${long}.xml)
expect(bad_key "swarm.n" ${EXE} --set swarm.n=0 --write-mjcf out.xml)
expect(no_value "write-mjcf" ${EXE} --write-mjcf)
expect(no_model "simulates no MuJoCo model"
       ${NO_MODEL} --set mode=seed --set pso.iterations=1
       --set pso.particles=2 --duration 0.5 --write-mjcf out.xml)

# a write: the model file alone, which loads and names the drones asked for
execute_process(COMMAND ${EXE} --set swarm.n=2 --quiet --write-mjcf out.xml
                WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc)
file(GLOB left RELATIVE ${DIR} ${DIR}/* ${DIR}/.*)
list(REMOVE_ITEM left a_folder)
if(NOT rc EQUAL 0 OR NOT left STREQUAL "out.xml")
  message(FATAL_ERROR "write: exit ${rc}, files ${left}")
endif()
file(READ ${DIR}/out.xml xml)
if(NOT xml MATCHES "name=\"cf1\"" OR xml MATCHES "name=\"cf2\"")
  message(FATAL_ERROR "write: out.xml does not hold drones cf0 and cf1 only")
endif()
file(REMOVE_RECURSE ${DIR})
