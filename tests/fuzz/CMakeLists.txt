# Replays the committed fuzz corpus (fuzz/corpus/) through the loaders of the normal build.
smc_add_test(corpus_replay_test corpus_replay_test.cc ${SMC_SOURCE_ROOT}/fuzz/fuzz_targets.cc
             LIBS smc_scenario smc_models smc_ensemble smc_diff)
