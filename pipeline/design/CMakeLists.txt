add_library(smc_design slicot.cc utkin.cc law_builder.cc)
target_link_libraries(smc_design PUBLIC smc_control Eigen3::Eigen PRIVATE slicot)
