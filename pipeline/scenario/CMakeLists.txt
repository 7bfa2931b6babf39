add_library(smc_scenario scenario.cc simulation_spec.cc integrator_spec.cc periscope_spec.cc optimisation_spec.cc ensemble_spec.cc
            diagram_spec.cc)
target_link_libraries(smc_scenario PUBLIC smc_design smc_models smc_common smc_simulate smc_periscope smc_ensemble
                      nlohmann_json::nlohmann_json)
