stenomap_test(test_sweep SOURCES test_sweep_plan.cpp test_sweep_cli.cpp LIBS stenomap_sweep)

# A real single-node Slurm (slurm-wlm + munge from scripts/install-deps.sh) on localhost:
# --emit-slurm's job array and dependent merge give the same rows as a local run.
add_test(NAME "test_sweep: a Slurm job array of shards and a dependent merge equal a local run"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_single_node.sh $<TARGET_FILE:stenomap>
                 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_experiment.yaml)
set_tests_properties("test_sweep: a Slurm job array of shards and a dependent merge equal a local run"
                     PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
