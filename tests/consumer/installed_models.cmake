# cmake -DPREFIX=<staging prefix> -P installed_models.cmake
# An installed experiment finds the installed models beside its bin/
# (PG_MJCF_DIR unset): ball_throw runs share/mujoco_playground/mjcf/
# ball_throw.xml as it is, so its --write-mjcf gives that file back.
set(model ${PREFIX}/share/mujoco_playground/mjcf/ball_throw.xml)
set(out ${PREFIX}/ball_throw_written.xml)
file(REMOVE ${out})
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PG_MJCF_DIR
                        ${PREFIX}/bin/ball_throw --quiet --write-mjcf ${out}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed ball_throw --write-mjcf: exit ${rc}: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${out} ${model}
                RESULT_VARIABLE differs)
if(differs)
  message(FATAL_ERROR "installed ball_throw did not run ${model}")
endif()
