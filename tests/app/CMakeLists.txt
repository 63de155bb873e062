# app/: the commands, driven through the binary (errors, help, info).
stenomap_test(test_app SOURCES test_cli_errors.cpp LIBS stenomap_io)
