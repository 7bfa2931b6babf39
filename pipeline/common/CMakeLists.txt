add_library(smc_common input_error.cc strict_yaml.cc yaml_limits.cc resource_bounds.cc progress.cc
            dense_decompositions.cc)
target_link_libraries(smc_common PUBLIC yaml-cpp Eigen3::Eigen)
