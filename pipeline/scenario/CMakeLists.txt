# The loader (scenario.cc) and one *_spec.cc per kind's sections (plus common_spec.cc).
file(GLOB spec_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_spec.cc)
add_library(smc_scenario scenario.cc yaml_defaults.cc ${spec_sources})
target_link_libraries(smc_scenario PUBLIC smc_design smc_models smc_common smc_simulate smc_periscope smc_ensemble
                      smc_compare nlohmann_json::nlohmann_json)
# Read once per run, not timed: SMC_REPORT_OPTIMISATION (top-level CMakeLists.txt).
target_compile_options(smc_scenario PRIVATE $<$<CONFIG:Release>:${SMC_REPORT_OPTIMISATION}>)
# All twelve sources as one unity translation unit (SMC_UNITY).
smc_unity(smc_scenario 12)
