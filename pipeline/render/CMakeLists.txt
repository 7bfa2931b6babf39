add_library(smc_render figure.cc osmesa_api.cc png_io.cc text.cc)
# OSMesa is not linked: osmesa_api.cc loads it with dlopen when a figure is drawn.
list(GET OSMESA_LINK_LIBRARIES 0 osmesa_library)
target_include_directories(smc_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(smc_render PRIVATE SMC_OSMESA_LIBRARY="${osmesa_library}")
# PNG: written with zlib (png_io.cc), read with libpng.
# The PNG bands are compressed on threads.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(smc_render PRIVATE smc_common Freetype::Freetype PNG::PNG ZLIB::ZLIB Threads::Threads
                      ${CMAKE_DL_LIBS})
