# Figures 28-33 as an experiment (response.h): the law, the critical gains, the runs and their
# cross-checks against the steady states.
add_library(smc_response response.cc figure_report.cc)
target_link_libraries(smc_response PUBLIC smc_scenario smc_design smc_steady_state smc_simulate smc_render
                      smc_compare smc_report)
