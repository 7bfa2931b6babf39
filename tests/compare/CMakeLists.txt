smc_add_test(cells_test approach_claims_test.cc cells_test.cc claims_test.cc table18_claims_test.cc
             LIBS smc_compare)
