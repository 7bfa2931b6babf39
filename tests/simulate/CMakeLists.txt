smc_add_test(simulate_test crosscheck_test.cc feedforward_offsets_test.cc integrator_test.cc simulate_test.cc metrics_test.cc
             sea_study_options_test.cc LIBS smc_simulate smc_models)
