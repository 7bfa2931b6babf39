add_library(smc_steady_state deviation.cc rounding.cc steady_state.cc)
target_link_libraries(smc_steady_state PUBLIC smc_control smc_common Ceres::ceres yaml-cpp)
# The sources as one unity translation unit (SMC_UNITY): 9.6 s CPU instead of 12 for two.
smc_unity(smc_steady_state)
# Tables 13-14 against the published ones and their report forms (comparison.h,
# steady_report.h): a target of its own, on the reference and the markdown helpers, so that
# the installed stage (cmake/SmcInstall.cmake) does not carry them.
add_library(smc_steady_state_forms comparison.cc steady_report.cc)
target_link_libraries(smc_steady_state_forms PUBLIC smc_steady_state smc_compare smc_report)
smc_unity(smc_steady_state_forms)
