# libFuzzer harnesses (configured only with -DSMC_FUZZ=ON and clang; `make fuzz` does it
# in its own build folder with -fsanitize=fuzzer-no-link,address,undefined everywhere).
foreach(target scenario model)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc fuzz_targets.cc)
  target_link_libraries(${target}_fuzzer PRIVATE smc_scenario smc_models)
  target_compile_definitions(${target}_fuzzer PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
  target_compile_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
