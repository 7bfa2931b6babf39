smc_add_test(strict_yaml_test strict_yaml_test.cc LIBS smc_common)
