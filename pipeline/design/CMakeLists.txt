add_library(smc_design law_builder.cc slicot.cc surface_audit.cc utkin.cc)
target_link_libraries(smc_design PUBLIC smc_control Eigen3::Eigen PRIVATE slicot)
# law_builder.cc, slicot.cc and surface_audit.cc as one unity translation unit (SMC_UNITY:
# 9 s CPU instead of 14); utkin.cc (14 s alone) stays alone.
smc_unity(smc_design)
set_source_files_properties(utkin.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
