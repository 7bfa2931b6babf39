smc_add_test(ensemble_test member_stream_test.cc member_plant_test.cc statistics_test.cc
             member_metrics_test.cc LIBS smc_ensemble smc_models)
# Scenario parsing and the job in process.
smc_add_test(ensemble_job_test ensemble_job_test.cc LIBS smc_runner)
# The command line as a process: threads, shards + merge, mpirun -np 2, checkpoint / resume.
smc_add_test(ensemble_cli_test ensemble_cli_test.cc LIBS smc_runner)
target_compile_definitions(ensemble_cli_test PRIVATE SMC_REPRO_BIN="$<TARGET_FILE:smc_repro>")
add_dependencies(ensemble_cli_test smc_repro)
