# Every stage folder with a CMakeLists.txt is a library target smc_<stage>.
# Order matters only through target_link_libraries, which CMake resolves lazily.
file(GLOB stage_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT stage_dirs)
foreach(dir ${stage_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
