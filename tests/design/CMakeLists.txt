smc_add_test(design_test design_test.cc surface_audit_test.cc LIBS smc_design smc_models)
smc_add_test(design_forms_test forms_test.cc LIBS smc_design_forms smc_models)
