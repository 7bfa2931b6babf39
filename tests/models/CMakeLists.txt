smc_add_test(models_test dynamics_test.cc LIBS smc_models Ceres::ceres)
