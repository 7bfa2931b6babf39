smc_add_test(common_test strict_yaml_test.cc progress_test.cc common_pieces_test.cc schema_test.cc input_log_test.cc
             LIBS smc_common smc_optimise nlohmann_json::nlohmann_json)
