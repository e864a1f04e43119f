# A check that the configuration alone decides is made before the run
# folder exists: runs EXE with --out OUT and ARGS (a ;-list), and passes
# when it exits 2, names MESSAGE on stderr and leaves OUT unwritten.
#   cmake -DEXE=... -DOUT=... "-DARGS=--set;camera.width=64"
#         -DMESSAGE=... -P rejected.cmake
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${EXE}" --quiet --out "${OUT}" ${ARGS}
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET
                TIMEOUT 300)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit ${rc}, expected 2: ${err}")
endif()
string(FIND "${err}" "${MESSAGE}" at)
if(at LESS 0)
  message(FATAL_ERROR "the error does not name '${MESSAGE}': ${err}")
endif()
if(EXISTS "${OUT}")
  message(FATAL_ERROR "${OUT} was written")
endif()
