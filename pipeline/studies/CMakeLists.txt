# The committed studies read back (reports/studies/): the full-size replicate studies and the
# calibration-mode studies, whose own result.json files the Table 15-18 reports cite; and the
# report forms of the periscope studies (*_report.cc): the replicate searches and their verdicts,
# the search protocol, a realisation spread, a sea's held-out score and the committed studies as
# the reports cite them.
add_library(smc_studies calibration_study.cc full_study.cc calibration_study_report.cc full_study_report.cc
            replicate_report.cc search_report.cc spread_report.cc sea_score_report.cc)
target_link_libraries(smc_studies PUBLIC smc_common smc_compare smc_periscope smc_report nlohmann_json::nlohmann_json)
# Unity build (SMC_UNITY) in two groups whose file-local helpers do not clash, the readers and
# the forms; sea_score_report.cc, in neither, is compiled alone.
if(SMC_UNITY)
  set_target_properties(smc_studies PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(calibration_study.cc full_study.cc PROPERTIES UNITY_GROUP readers)
  set_source_files_properties(calibration_study_report.cc full_study_report.cc replicate_report.cc search_report.cc
                              spread_report.cc PROPERTIES UNITY_GROUP forms)
endif()
