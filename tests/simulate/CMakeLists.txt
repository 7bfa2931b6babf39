smc_add_test(simulate_test integrator_test.cc simulate_test.cc metrics_test.cc LIBS smc_simulate smc_models)
