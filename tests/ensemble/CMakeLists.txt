smc_add_test(ensemble_test member_stream_test.cc member_plant_test.cc statistics_test.cc
             member_metrics_test.cc bootstrap_test.cc periscope_members_test.cc member_json_test.cc
             members_file_test.cc claims_test.cc ensemble_figures_test.cc
             ensemble_report_test.cc replicate_shard_file_test.cc LIBS smc_ensemble smc_models)
# Scenario parsing and the job in process; the command line as a process (threads, shards +
# merge, mpirun -np 2, checkpoint / resume): both in runner_test (tests/CMakeLists.txt).
smc_add_runner_tests(ensemble_job_test.cc ensemble_cli_test.cc periscope_spec_test.cc
                     ensemble_speed_cli_test.cc)
