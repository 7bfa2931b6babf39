smc_add_test(render_test figure_test.cc pixels_test.cc LIBS smc_render PNG::PNG)
add_executable(render_demo render_demo.cc)
target_link_libraries(render_demo PRIVATE smc_render)
