# The generated models in mjcf/ (mjcf/models.txt): each is what its
# experiment's --write-mjcf writes now and loads and steps in MuJoCo's stock
# mujoco-testspeed (Debian's libmujoco-samples); --write-mjcf's bad input.
find_program(PG_MUJOCO_TESTSPEED mujoco-testspeed)
file(STRINGS ${PROJECT_SOURCE_DIR}/mjcf/models.txt pg_mjcf_lines
     REGEX "^[^#]")
foreach(line ${pg_mjcf_lines})
  string(REPLACE " " ";" words "${line}")
  list(POP_FRONT words file dof kind exe)
  if(NOT PG_MUJOCO_TESTSPEED)
    message(WARNING "mujoco-testspeed not found (libmujoco-samples): "
            "test mjcf.${file} not registered")
    continue()
  endif()
  add_test(NAME mjcf.${file}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}>
                   "-DARGS=${words}" -DFILE=${PROJECT_SOURCE_DIR}/mjcf/${file}
                   -DOUT=${PROJECT_BINARY_DIR}/mjcf_check/${file}
                   -DTESTSPEED=${PG_MUJOCO_TESTSPEED} -DDOF=${dof}
                   -DKIND=${kind}
                   -P ${CMAKE_CURRENT_LIST_DIR}/check_model.cmake)
  set_tests_properties(mjcf.${file} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/mjcf_check)

add_test(NAME mjcf.write_errors
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:swarm_flight>
                 -DNO_MODEL=$<TARGET_FILE:fl_lqr_pso>
                 -DDIR=${PROJECT_BINARY_DIR}/mjcf_check/errors
                 -P ${CMAKE_CURRENT_LIST_DIR}/write_errors.cmake)
set_tests_properties(mjcf.write_errors PROPERTIES LABELS unit TIMEOUT 60)

if(PG_MUJOCO_TESTSPEED)
  add_test(NAME mjcf.sizes
           COMMAND ${CMAKE_COMMAND} -DSWARM=$<TARGET_FILE:swarm_flight>
                   -DHUNT=$<TARGET_FILE:hunt>
                   -DTESTSPEED=${PG_MUJOCO_TESTSPEED}
                   -DDIR=${PROJECT_BINARY_DIR}/mjcf_check/sizes
                   -P ${CMAKE_CURRENT_LIST_DIR}/sizes.cmake)
  set_tests_properties(mjcf.sizes PROPERTIES LABELS unit TIMEOUT 60)
endif()
