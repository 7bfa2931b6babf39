smc_add_test(cells_test cells_test.cc LIBS smc_compare)
