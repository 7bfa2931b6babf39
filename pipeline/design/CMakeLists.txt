add_library(smc_design law_builder.cc slicot.cc surface_audit.cc utkin.cc)
target_link_libraries(smc_design PUBLIC smc_control Eigen3::Eigen PRIVATE slicot)
