# Block diagrams of the closed loop (Figures 27, 34 and diagram.svg of every simulation report),
# laid out and rendered in-process by Graphviz's C library.
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
add_library(smc_diagram dot.cc graphviz.cc loop_diagram.cc)
target_link_libraries(smc_diagram PUBLIC smc_simulate smc_periscope PRIVATE PkgConfig::GVC)
