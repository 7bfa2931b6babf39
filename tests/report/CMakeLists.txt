smc_add_test(report_test git_state_test.cc report_dir_test.cc failure_output_test.cc
             report_writing_test.cc samples_csv_test.cc LIBS smc_report smc_compare smc_common)
