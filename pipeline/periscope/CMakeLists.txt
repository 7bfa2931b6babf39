add_library(smc_periscope trim_wave_disturbance.cc periscope_case.cc evaluate.cc calibration.cc
            approach.cc optimise_design.cc)
target_link_libraries(smc_periscope PUBLIC smc_simulate smc_waves smc_design smc_models smc_optimise
                      Eigen3::Eigen)

# Milliseconds per evaluation and scheme (not a test; build on demand: --target periscope_bench).
add_executable(periscope_bench EXCLUDE_FROM_ALL periscope_bench.cc)
target_link_libraries(periscope_bench PRIVATE smc_periscope smc_models)
target_compile_definitions(periscope_bench PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
