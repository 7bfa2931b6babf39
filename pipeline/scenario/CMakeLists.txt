add_library(smc_scenario scenario.cc)
target_link_libraries(smc_scenario PUBLIC smc_design smc_models smc_common nlohmann_json::nlohmann_json)
