# A benchmark, not a test: built by `make bench` (and --target smc_bench), not by `make build`.
add_executable(smc_bench EXCLUDE_FROM_ALL bench_main.cc whole_process.cc wave_ensemble.cc)
# The stages it times, through their entry points; never the runner (which only formats).
target_link_libraries(smc_bench PRIVATE smc_response smc_periscope smc_scenario smc_steady_state smc_ensemble
                      smc_render smc_report)
target_compile_definitions(smc_bench PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}"
                           SMC_BUILD_DIR="${CMAKE_BINARY_DIR}")
set_target_properties(smc_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/pipeline)
