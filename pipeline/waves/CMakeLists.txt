add_library(smc_waves sea_spectrum.cc hull_profile.cc simd.cc fast_math.cc table_kernels.cc
            wave_field.cc)
target_link_libraries(smc_waves PUBLIC smc_models Eigen3::Eigen)
# No fused multiply-add anywhere in the wave loads: the AVX2 and AVX-512 clones of the kernels
# (simd.h) then give the SSE2 numbers bit for bit (GNU mode defaults to -ffp-contract=fast).
target_compile_options(smc_waves PRIVATE -ffp-contract=off)
smc_unity(smc_waves)

# Timing and summary numbers (not a test; build on demand: --target waves_bench).
add_executable(waves_bench EXCLUDE_FROM_ALL waves_bench.cc)
target_link_libraries(waves_bench PRIVATE smc_waves smc_models)
target_compile_definitions(waves_bench PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
