smc_add_test(git_state_test git_state_test.cc LIBS smc_report)
smc_add_test(report_dir_test report_dir_test.cc LIBS smc_report)
smc_add_test(failure_output_test failure_output_test.cc LIBS smc_report smc_compare smc_common)
