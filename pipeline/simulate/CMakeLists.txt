add_library(smc_simulate integrator.cc simulate.cc metrics.cc)
target_link_libraries(smc_simulate PUBLIC smc_control Eigen3::Eigen Boost::headers)
