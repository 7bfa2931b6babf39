add_library(smc_simulate crosscheck.cc feedforward_offsets.cc integrator.cc metrics.cc simulate.cc)
target_link_libraries(smc_simulate PUBLIC smc_control Eigen3::Eigen Boost::headers)
