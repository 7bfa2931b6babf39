add_library(smc_optimise optimiser.cc)
target_link_libraries(smc_optimise PUBLIC Threads::Threads PRIVATE NLopt::nlopt smc_common)
