smc_add_test(optimise_test optimiser_test.cc once_cache_test.cc sqp_test.cc LIBS smc_optimise)
