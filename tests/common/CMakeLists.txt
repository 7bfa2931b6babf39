smc_add_test(strict_yaml_test strict_yaml_test.cc LIBS smc_common)
smc_add_test(progress_test progress_test.cc LIBS smc_common smc_optimise)
