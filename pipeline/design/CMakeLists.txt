add_library(smc_design law_builder.cc slicot.cc surface_audit.cc utkin.cc)
target_link_libraries(smc_design PUBLIC smc_control Eigen3::Eigen PRIVATE slicot)
# law_builder.cc, slicot.cc and surface_audit.cc as one unity translation unit (SMC_UNITY:
# 9 s CPU instead of 14); utkin.cc (14 s alone) stays alone.
smc_unity(smc_design)
set_source_files_properties(utkin.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The designs against the printed laws and tables (law_comparison.h, case_audit.h) and their
# report forms (laws_report.h): a target of its own, on the reference and the markdown
# helpers, so that the installed stage (cmake/SmcInstall.cmake) does not carry them.
add_library(smc_design_forms case_audit.cc law_comparison.cc laws_report.cc)
target_link_libraries(smc_design_forms PUBLIC smc_design smc_compare smc_report)
smc_unity(smc_design_forms)
