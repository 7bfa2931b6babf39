# tests/ mirrors pipeline/: one folder per stage.

# Every *_test.cc of the calling folder is one test program linked against the runner (and so
# every stage), with the path of smc_repro for tests that run it as a process.
function(smc_add_runner_tests)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    smc_add_test(${name} ${src} LIBS smc_runner)
    target_compile_definitions(${name} PRIVATE SMC_REPRO_BIN="$<TARGET_FILE:smc_repro>")
    add_dependencies(${name} smc_repro)
  endforeach()
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_dirs)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
