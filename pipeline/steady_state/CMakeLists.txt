add_library(smc_steady_state deviation.cc rounding.cc steady_state.cc)
target_link_libraries(smc_steady_state PUBLIC smc_control smc_common Ceres::ceres yaml-cpp)
# The sources as one unity translation unit (SMC_UNITY): 9.6 s CPU instead of 12 for two.
smc_unity(smc_steady_state)
