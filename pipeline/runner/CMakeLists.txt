# One job file per scenario kind (*_job.cc) plus the dispatch in job.cc.
file(GLOB job_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_job.cc)
add_library(smc_runner job.cc cli_outcome.cc report_store.cc reproduce.cc watch.cc
            ${job_sources})
target_link_libraries(smc_runner PUBLIC smc_scenario smc_steady_state smc_design smc_compare smc_report
                      smc_simulate smc_render smc_waves smc_periscope smc_periscope_report smc_response smc_studies
                      smc_diagram smc_store smc_periscope_store smc_diff NLopt::nlopt Threads::Threads)
# The stages' comparisons and report forms that the jobs call (kept out of the installed stages).
target_link_libraries(smc_runner PUBLIC smc_steady_state_forms smc_design_forms)
# The result store of `run` and `reproduce` (report_store.h): under build/ unless --store says.
target_compile_definitions(smc_runner PRIVATE SMC_DEFAULT_STORE_DIR="${CMAKE_BINARY_DIR}/store")

add_executable(smc_repro main.cc)
target_link_libraries(smc_repro PRIVATE smc_runner smc_diff CLI11::CLI11)
target_compile_definitions(smc_repro PRIVATE SMC_DEFAULT_STORE_DIR="${CMAKE_BINARY_DIR}/store")
set_target_properties(smc_repro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/pipeline)
# Read once per run, not timed: SMC_REPORT_OPTIMISATION (top-level CMakeLists.txt).
target_compile_options(smc_runner PRIVATE $<$<CONFIG:Release>:${SMC_REPORT_OPTIMISATION}>)
target_compile_options(smc_repro PRIVATE $<$<CONFIG:Release>:${SMC_REPORT_OPTIMISATION}>)
# Unity build (SMC_UNITY) in named groups of job files whose file-local helpers do not clash
# (several jobs have their own Row, Cell, DesignJson, CaseJson...): a source in no group is
# compiled alone. A new job file may join a group whose files define none of its names.
if(SMC_UNITY)
  set_target_properties(smc_runner PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  foreach(group IN ITEMS
      "summary_job.cc approach_job.cc control_laws_job.cc"
      "steady_state_job.cc optimisation_job.cc ensemble_shard_job.cc diagram_job.cc"
      "ensemble_job.cc simulation_job.cc replicate_shard_job.cc job.cc"
      "gain_audit_job.cc periscope_ensemble_job.cc cli_outcome.cc report_store.cc reproduce.cc watch.cc")
    string(REPLACE " " ";" files "${group}")
    list(GET files 0 first)
    string(REPLACE ".cc" "" name "${first}")
    set_source_files_properties(${files} PROPERTIES UNITY_GROUP ${name})
  endforeach()
endif()
