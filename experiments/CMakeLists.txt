# Experiment binaries, built to build/bin/<name>. `experiments` below is
# the explicit registration list; each experiment's folder has an
# experiment.cmake that defines its target (and optional helper library) and
# sets PG_SMOKE_ARGS_<name>, the short headless arguments of its smoke test
# (tests/experiments/tests.cmake runs every registered experiment).
set(experiments ball_throw swarm_flight cf_attitude_analysis cf_sysid hunt pingpong fl_lqr_pso formation payload)

foreach(exp ${experiments})
  include(${exp}/experiment.cmake)
  target_compile_options(${exp} PRIVATE ${PG_WARNINGS})
endforeach()
set(PG_EXPERIMENTS ${experiments} CACHE INTERNAL "registered experiments")

# tools beside the experiments: no run folder, so no smoke.<name> test
include(cf_firmware_replay/tool.cmake)
include(sweep/tool.cmake)
include(arm_lpv/tool.cmake)
