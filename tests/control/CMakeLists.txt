smc_add_test(control_law_test control_law_test.cc LIBS smc_control)
