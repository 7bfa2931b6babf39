smc_add_test(design_test design_test.cc surface_audit_test.cc LIBS smc_design smc_models)
