add_library(smc_report provenance.cc report_dir.cc markdown.cc)
target_link_libraries(smc_report PUBLIC nlohmann_json::nlohmann_json PRIVATE Ceres::ceres Eigen3::Eigen yaml-cpp)
target_compile_definitions(smc_report PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
