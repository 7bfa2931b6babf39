add_library(smc_steady_state steady_state.cc)
target_link_libraries(smc_steady_state PUBLIC smc_control Ceres::ceres)
