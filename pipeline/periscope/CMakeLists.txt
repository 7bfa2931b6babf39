add_library(smc_periscope trim_wave_disturbance.cc periscope_case.cc evaluate.cc calibration.cc
            approach.cc optimise_design.cc realisation_spread.cc replicates.cc
            session.cc table_study.cc comparison_study.cc ensemble_designs.cc sea_structure.cc
            joint_calibration.cc sea_score.cc sea_study.cc approach_study.cc)
target_link_libraries(smc_periscope PUBLIC smc_simulate smc_waves smc_design smc_models smc_optimise smc_compare
                      Eigen3::Eigen)
# The report forms of the stage's results (*_report.cc): markdown tables and sentences built
# from result fields; the runner's jobs assemble them into reports.
add_library(smc_periscope_report table_study_report.cc comparison_report.cc approach_report.cc)
target_link_libraries(smc_periscope_report PUBLIC smc_periscope smc_report smc_compare smc_studies)

# Unity batches of 5 sources (SMC_UNITY): a touched source recompiles its batch only.
smc_unity(smc_periscope 5)
# The Session's entries in the result store (session_entries.h): the codecs of the stage's result
# types (session_codec.h) and the SessionStore (session_store.h) over pipeline/store. A library of
# its own so that the stage does not link the store; the runner hands one to its Sessions. No
# unity batches: each source keeps its file-local helpers (codec_fields.h's readers) to itself.
add_library(smc_periscope_store session_codec.cc study_codec.cc session_entries.cc)
target_link_libraries(smc_periscope_store PUBLIC smc_periscope smc_store nlohmann_json::nlohmann_json)
