stenomap_test(test_sweep SOURCES test_sweep_plan.cpp test_sweep_cli.cpp LIBS stenomap_sweep)

# A real single-node Slurm (slurm-wlm + munge from scripts/install-deps.sh) on localhost:
# --emit-slurm's job array and dependent merge give the same rows as a local run.
add_test(NAME "test_sweep: a Slurm job array of shards and a dependent merge equal a local run"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_single_node.sh $<TARGET_FILE:stenomap>
                 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_experiment.yaml)
set_tests_properties("test_sweep: a Slurm job array of shards and a dependent merge equal a local run"
                     PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The sweep's CSVs are plain: pandas reads them as they are (a peer test with Debian's
# python3 and python3-pandas from scripts/install-deps.sh).
add_test(NAME "test_sweep: pandas.read_csv reads results.csv and table.csv with no options"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pandas_reads_results.py $<TARGET_FILE:stenomap>
                 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_experiment.yaml ${CMAKE_CURRENT_BINARY_DIR}/pandas_sweep)
set_tests_properties("test_sweep: pandas.read_csv reads results.csv and table.csv with no options"
                     PROPERTIES TIMEOUT 300)
