smc_add_test(response_test figure_runs_test.cc LIBS smc_response smc_models)
