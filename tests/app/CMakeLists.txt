# app/: the commands, driven through the binary (errors, help, info).
stenomap_test(test_app SOURCES test_cli_errors.cpp test_cpr_cli.cpp test_backend_cli.cpp LIBS stenomap_io stenomap_render stenomap_eval)
