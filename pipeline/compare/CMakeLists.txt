add_library(smc_compare reference.cc cells.cc)
target_link_libraries(smc_compare PUBLIC smc_common yaml-cpp)
