smc_add_test(diagram_test diagram_test.cc LIBS smc_diagram smc_periscope smc_models)
# A benchmark, not a test: built on demand (--target diagram_demo).
add_executable(diagram_demo EXCLUDE_FROM_ALL diagram_demo.cc)
target_link_libraries(diagram_demo PRIVATE smc_diagram smc_periscope smc_models)
target_compile_definitions(diagram_demo PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
