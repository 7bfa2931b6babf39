smc_add_test(render_test figure_test.cc pixels_test.cc LIBS smc_render PNG::PNG)
# A benchmark, not a test: built on demand (--target render_demo).
add_executable(render_demo EXCLUDE_FROM_ALL render_demo.cc)
target_link_libraries(render_demo PRIVATE smc_render)
