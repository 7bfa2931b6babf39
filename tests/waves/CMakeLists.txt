smc_add_test(waves_test sea_spectrum_test.cc hull_profile_test.cc wave_field_test.cc fast_math_test.cc options_validate_test.cc
             simd_test.cc orbital_test.cc LIBS smc_waves smc_models)
