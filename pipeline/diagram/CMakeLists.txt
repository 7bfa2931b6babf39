# Block diagrams of the closed loop (Figures 27, 34 and diagram.svg of every simulation report),
# laid out and rendered in-process by Graphviz's C library.
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
add_library(smc_diagram diagram_report.cc dot.cc graphviz.cc loop_diagram.cc)
# Graphviz is not linked: graphviz.cc loads libgvc with dlopen when a diagram is drawn.
list(GET GVC_LINK_LIBRARIES 0 gvc_library)
target_include_directories(smc_diagram PRIVATE ${GVC_INCLUDE_DIRS})
target_compile_definitions(smc_diagram PRIVATE SMC_GVC_LIBRARY="${gvc_library}")
target_link_libraries(smc_diagram PUBLIC smc_simulate smc_periscope smc_common smc_report PRIVATE ${CMAKE_DL_LIBS})
smc_unity(smc_diagram)
