add_library(smc_models model_loader.cc)
target_link_libraries(smc_models PUBLIC smc_common Eigen3::Eigen)
