# tests/ mirrors pipeline/: one folder per stage.

# smc_add_runner_tests([source...]): the given test sources of the calling folder (every
# *_test.cc when none is given) join the one test program linked against the runner (and so
# every stage), runner_test, defined below once every folder has been read: one link of the
# runner instead of one per file. Its tests are named runner_test.<Suite>.<Case>.
function(smc_add_runner_tests)
  if(ARGN)
    list(TRANSFORM ARGN PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE test_sources)
  else()
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  endif()
  set_property(GLOBAL APPEND PROPERTY SMC_RUNNER_TEST_SOURCES ${test_sources})
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_dirs)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The runner-linked tests, with the path of smc_repro for those that run it as a process
# (built by the default target, as `make test` does, before ctest runs).
get_property(runner_test_sources GLOBAL PROPERTY SMC_RUNNER_TEST_SOURCES)
if(runner_test_sources)
  smc_add_test(runner_test ${runner_test_sources} LIBS smc_runner)
  # Two unity translation units of about 14 sources instead of four of 8 (SMC_UNITY).
  smc_unity(runner_test 14)
  target_compile_definitions(runner_test PRIVATE SMC_REPRO_BIN="$<TARGET_FILE:smc_repro>")
endif()
