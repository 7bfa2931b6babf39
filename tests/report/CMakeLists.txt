smc_add_test(git_state_test git_state_test.cc LIBS smc_report)
