smc_add_test(diff_test cells_test.cc published_summary_test.cc report_diff_test.cc tolerance_test.cc LIBS smc_diff)
