# cmake -DEXE=<experiment> -DARGS=<a;b> -DFILE=<mjcf/x.xml> -DOUT=<scratch>
#       -DTESTSPEED=<mujoco-testspeed> -DDOF=<n> -DKIND=<generated|source>
#       -P check_model.cmake
# The checked-in FILE is what EXE ARGS --write-mjcf writes now, and MuJoCo's
# stock mujoco-testspeed loads it and steps it (with control noise) with DOF
# degrees of freedom. The stock tools exit 0 even on a load error, so their
# output is read.
file(REMOVE ${OUT})
execute_process(COMMAND ${EXE} ${ARGS} --quiet --write-mjcf ${OUT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT})
  message(FATAL_ERROR "${EXE} --write-mjcf failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${FILE}
                RESULT_VARIABLE differs)
if(differs AND KIND STREQUAL "generated")
  message(FATAL_ERROR "${FILE} is not what `${EXE} ${ARGS} --write-mjcf` "
          "writes now (${OUT}); after a generator change run "
          "bash tools/write_mjcf.sh")
elseif(differs)
  message(FATAL_ERROR "${EXE} ${ARGS} no longer runs ${FILE} as it is "
          "(it writes ${OUT}): mjcf/models.txt or the file is out of date")
endif()
execute_process(COMMAND ${TESTSPEED} ${FILE} 200 1 0.01
                OUTPUT_VARIABLE out ERROR_VARIABLE out2 RESULT_VARIABLE rc)
string(APPEND out "${out2}")
if(NOT rc EQUAL 0 OR out MATCHES "Error" OR
   NOT out MATCHES "Steps per second")
  message(FATAL_ERROR "mujoco-testspeed ${FILE}: ${out}")
endif()
if(NOT out MATCHES "Degrees of freedom *: *${DOF}\n")
  message(FATAL_ERROR "mujoco-testspeed ${FILE}: expected ${DOF} degrees of "
          "freedom: ${out}")
endif()
file(REMOVE ${OUT})
