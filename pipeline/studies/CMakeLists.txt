# The committed studies read back (reports/studies/): the full-size replicate studies and the
# calibration-mode studies, whose own result.json files the Table 15-18 reports cite.
add_library(smc_studies calibration_study.cc full_study.cc)
target_link_libraries(smc_studies PUBLIC smc_common smc_compare smc_periscope nlohmann_json::nlohmann_json)
smc_unity(smc_studies)
