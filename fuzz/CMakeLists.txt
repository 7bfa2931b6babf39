# libFuzzer harnesses (configured only with -DSMC_FUZZ=ON and clang; `make fuzz` does it
# in its own build folder with -fsanitize=fuzzer-no-link,address,undefined everywhere).
# scenario, model: the loaders; shard, checkpoint: the members files read back by `merge` and
# resumed by `ensemble`; result_json: result.json as `diff` reads it (fuzz_targets.h).
foreach(target scenario model shard checkpoint result_json)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc fuzz_targets.cc)
  target_link_libraries(${target}_fuzzer PRIVATE smc_scenario smc_models smc_ensemble smc_diff)
  target_compile_definitions(${target}_fuzzer PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
  target_compile_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
