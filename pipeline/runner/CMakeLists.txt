add_library(smc_runner job.cc steady_state_job.cc control_laws_job.cc gain_audit_job.cc)
target_link_libraries(smc_runner PUBLIC smc_scenario smc_steady_state smc_design smc_compare smc_report)

add_executable(smc_repro main.cc)
target_link_libraries(smc_repro PRIVATE smc_runner CLI11::CLI11 Threads::Threads)
set_target_properties(smc_repro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/pipeline)
