add_library(smc_control INTERFACE)
target_link_libraries(smc_control INTERFACE smc_models Eigen3::Eigen)
