add_library(smc_common input_error.cc strict_yaml.cc)
target_link_libraries(smc_common PUBLIC yaml-cpp Eigen3::Eigen)
