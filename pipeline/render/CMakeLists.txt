add_library(smc_render figure.cc png_io.cc text.cc)
target_link_libraries(smc_render PUBLIC PkgConfig::OSMESA PRIVATE Freetype::Freetype PNG::PNG)
