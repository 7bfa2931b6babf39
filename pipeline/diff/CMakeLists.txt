# smc_repro diff: report trees compared cell by cell (docs/report_diff.md).
add_library(smc_diff cells.cc diff_command.cc published_summary.cc report_diff.cc tolerance.cc tree_io.cc)
target_link_libraries(smc_diff PUBLIC smc_common nlohmann_json::nlohmann_json)
smc_unity(smc_diff)
