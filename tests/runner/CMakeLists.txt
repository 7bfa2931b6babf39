# Every *_test.cc here is one test program linked against the runner (and so every stage).
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  smc_add_test(${name} ${src} LIBS smc_runner)
  target_compile_definitions(${name} PRIVATE SMC_REPRO_BIN="$<TARGET_FILE:smc_repro>")
  add_dependencies(${name} smc_repro)
endforeach()
