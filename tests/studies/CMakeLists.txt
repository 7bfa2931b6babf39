# The committed studies read back and the studies' report forms (pipeline/studies/).
smc_add_test(studies_test calibration_study_test.cc optimiser_verdict_test.cc LIBS smc_studies)
# The protocol report's tests run a job: they join the runner-linked test program
# (tests/CMakeLists.txt).
smc_add_runner_tests(protocol_report_test.cc)
