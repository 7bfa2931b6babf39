add_library(smc_periscope trim_wave_disturbance.cc periscope_case.cc evaluate.cc calibration.cc
            approach.cc optimise_design.cc realisation_spread.cc replicates.cc
            session.cc table_study.cc comparison_study.cc ensemble_designs.cc sea_structure.cc
            joint_calibration.cc sea_score.cc sea_study.cc)
target_link_libraries(smc_periscope PUBLIC smc_simulate smc_waves smc_design smc_models smc_optimise smc_compare
                      Eigen3::Eigen)

# Unity batches of 5 sources (SMC_UNITY): a touched source recompiles its batch only.
smc_unity(smc_periscope 5)
