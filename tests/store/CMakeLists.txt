smc_add_test(store_test store_test.cc LIBS smc_store)
