add_library(smc_compare approach_claims.cc cells.cc claims.cc reference.cc table18_claims.cc)
target_link_libraries(smc_compare PUBLIC smc_common yaml-cpp)
smc_unity(smc_compare)
