stenomap_test(test_sweep SOURCES test_sweep_plan.cpp test_sweep_cli.cpp LIBS stenomap_sweep)
