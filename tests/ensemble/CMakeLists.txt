smc_add_test(ensemble_test member_stream_test.cc member_plant_test.cc statistics_test.cc
             member_metrics_test.cc LIBS smc_ensemble smc_models)
# Scenario parsing, the job and the command line (smc_repro as a process).
smc_add_test(ensemble_job_test ensemble_job_test.cc LIBS smc_runner)
target_compile_definitions(ensemble_job_test PRIVATE SMC_REPRO_BIN="$<TARGET_FILE:smc_repro>")
add_dependencies(ensemble_job_test smc_repro)
