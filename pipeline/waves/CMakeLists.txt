add_library(smc_waves sea_spectrum.cc hull_profile.cc fast_math.cc wave_field.cc)
target_link_libraries(smc_waves PUBLIC smc_models Eigen3::Eigen)

# Timing and summary numbers (not a test; build on demand: --target waves_bench).
add_executable(waves_bench EXCLUDE_FROM_ALL waves_bench.cc)
target_link_libraries(waves_bench PRIVATE smc_waves smc_models)
target_compile_definitions(waves_bench PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
