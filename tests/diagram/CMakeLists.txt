smc_add_test(diagram_test diagram_test.cc LIBS smc_diagram smc_periscope smc_models)
