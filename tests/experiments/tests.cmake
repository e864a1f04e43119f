# smoke test of every registered experiment (experiments/CMakeLists.txt)
add_executable(smoke_check ${CMAKE_CURRENT_LIST_DIR}/smoke_check.cc)
target_link_libraries(smoke_check PRIVATE pg_core)
set_target_properties(smoke_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/tests)
foreach(exp ${PG_EXPERIMENTS})
  add_test(NAME smoke.${exp}
           COMMAND smoke_check $<TARGET_FILE:${exp}>
                   ${CMAKE_BINARY_DIR}/smoke/${exp} ${PG_SMOKE_ARGS_${exp}})
  set_tests_properties(smoke.${exp} PROPERTIES LABELS smoke TIMEOUT 600)
endforeach()
# the egl backend end to end
add_test(NAME smoke.ball_throw.egl
         COMMAND smoke_check $<TARGET_FILE:ball_throw>
                 ${CMAKE_BINARY_DIR}/smoke/ball_throw_egl --duration 0.3
                 --set render.backend=egl)
set_tests_properties(smoke.ball_throw.egl PROPERTIES LABELS smoke TIMEOUT 600)

# divergence and ctrl-c handling, end to end
add_executable(failure_check ${CMAKE_CURRENT_LIST_DIR}/failure_check.cc)
target_link_libraries(failure_check PRIVATE pg_core)
set_target_properties(failure_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/tests)
# hunt's video ends 3 s after the encirclement and the run then races on
# at ~140x real time: keep it recording so that the 600 s run is still
# going when Ctrl-C comes
set(pg_failure_args_hunt --set video.after_encircled_s=1000000)
foreach(exp ball_throw swarm_flight hunt payload)
  if(TARGET ${exp})
    add_test(NAME failure.${exp}
             COMMAND failure_check $<TARGET_FILE:${exp}>
                     ${CMAKE_BINARY_DIR}/failure/${exp} 4
                     ${pg_failure_args_${exp}})
    set_tests_properties(failure.${exp} PROPERTIES LABELS smoke)
    pg_set_time_limit(failure.${exp} 300)
  endif()
endforeach()

# parameters declared once, end to end: an old spelling is rejected naming
# the new key, and a shared key an experiment does not use is not offered
# (both exit 2 before a run folder is written)
set(pg_param_cases
  "ball_throw|ball.speed=3|'ball.speed' is now 'launcher.speed_m_s'"
  "ball_throw|sim.timestep=0.001|'sim.timestep' is now 'sim.timestep_s'"
  "cf_attitude_analysis|plant.mass=0.03|'plant.mass' is now 'crazyflie.mass_kg'"
  "cf_sysid|stand.dt=0.001|'stand.dt' is now 'stand.timestep_s'"
  "cf_sysid|sim.integrator=Euler|unknown parameter 'sim.integrator'"
  "swarm_flight|swarm.mass=0.03|'swarm.mass' is now 'crazyflie.mass_kg'"
  "swarm_flight|formation.speed=0.3|'formation.speed' is now 'formation.speed_m_s'"
  "swarm_flight|sim.integrator=Euler|unknown parameter 'sim.integrator'"
  "hunt|hunt.l=0.8|'hunt.l' is now 'hunt.l_m'"
  "hunt|swarm.mass=0.03|'swarm.mass' is now 'crazyflie.mass_kg'"
  "hunt|avoid.c1=5|'avoid.c1' is now 'avoid.c1_1_s2'"
  "hunt|log.decimation=2|unknown parameter 'log.decimation'"
  "cf_sysid|run.duration_s=4000|parameter 'run.duration_s': 4000 s"
  "fl_lqr_pso|run.duration_s=1000|parameter 'run.duration_s': 1000 s"
  "pingpong|launcher.speed=5|'launcher.speed' is now 'launcher.speed_m_s'"
  "pingpong|aero.drag_coefficient=0.5|'aero.drag_coefficient' is now 'ball.drag_coefficient'"
  "pingpong|sim.timestep=0.0005|'sim.timestep' is now 'sim.timestep_s'"
  "pingpong|sim.integrator=RK4|unknown parameter 'sim.integrator'"
  "payload|frame.quads=3|frame.layout = square holds 4 quadrotors"
  "payload|sensor.period_s=0.00015|sensor.period_s must be a whole multiple"
  "payload|ga.population=2|parameter 'ga.population': 2 is outside")
foreach(case ${pg_param_cases})
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 exp)
  list(GET parts 1 assignment)
  list(GET parts 2 message)
  if(TARGET ${exp})
    add_test(NAME params.${exp}.${assignment}
             COMMAND ${exp} --quiet --out ${CMAKE_BINARY_DIR}/params_check/${exp}
                     --set ${assignment})
    set_tests_properties(params.${exp}.${assignment} PROPERTIES
                         LABELS smoke PASS_REGULAR_EXPRESSION "${message}")
  endif()
endforeach()

# pingpong: --duration is per throw, so the SIGINT falls within the throw
if(TARGET pingpong)
  add_test(NAME failure.pingpong
           COMMAND failure_check $<TARGET_FILE:pingpong>
                   ${CMAKE_BINARY_DIR}/failure/pingpong 12
                   --set throws.n=2 --set camera.calibrate=false
                   --set camera.width=480
                   --set camera.height=300)
  # also hostile (issue 10): Ctrl-C must stop it within the throw
  set_tests_properties(failure.pingpong PROPERTIES LABELS "smoke;hostile")
  pg_set_time_limit(failure.pingpong 300)
endif()
