smc_add_test(steady_state_test steady_state_test.cc rounding_test.cc deviation_test.cc
             LIBS smc_steady_state smc_design smc_models)
smc_add_test(steady_state_forms_test comparison_test.cc LIBS smc_steady_state_forms)
smc_add_test(steady_state_published_test published_steady_test.cc
             LIBS smc_steady_state_forms smc_scenario smc_design smc_models)
