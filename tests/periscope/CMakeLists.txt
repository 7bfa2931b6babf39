# One test program for the periscope stage (one link instead of eight; docs/building.md).
smc_add_test(periscope_test periscope_test.cc calibration_test.cc optimise_design_test.cc
             realisation_spread_test.cc search_protocol_test.cc calibration_modes_test.cc
             replicates_test.cc session_test.cc options_validate_test.cc table_study_test.cc
             law_properties_test.cc sea_study_test.cc table_study_report_test.cc comparison_report_test.cc
             approach_study_test.cc session_entries_test.cc
             LIBS smc_periscope smc_periscope_report smc_periscope_store smc_scenario smc_models)
# The store-backed Session's report test runs a job: it joins the runner-linked test program
# (tests/CMakeLists.txt).
smc_add_runner_tests(study_entries_test.cc)
