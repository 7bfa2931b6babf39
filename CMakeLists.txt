cmake_minimum_required(VERSION 3.25)
project(smc_depth_control VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# A static library does not wait for the libraries it links to be archived.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# SMC_WERROR: warnings are errors. ON by default so that every developer build fails where CI
# would (the Makefile and .ci/run pass it explicitly); a packager may turn it off.
option(SMC_WERROR "Treat compiler warnings as errors" ON)
# SMC_PCH: precompile the heavy third-party headers once for all targets (cmake/SmcTargets.cmake).
# OFF by default, and in the Makefile, because ccache does not cache a
# translation unit that uses a precompiled header (without sloppiness=pch_defines,time_macros),
# and because it saves nothing on top of the unity builds (SMC_UNITY) in a clean build without
# ccache either (551 s CPU with it, 515 s without; docs/building.md).
option(SMC_PCH "Precompile the heavy third-party headers" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# SMC_PYTHON: the Python module smc_depth (python/, issue 23), pybind11 over the stages. The
# stage libraries are then compiled position-independent (-fPIC, with
# -fno-semantic-interposition so that calls inside a library are inlined as before): they are
# linked into the shared module as well as into the programs. The interpreter is Debian's
# /usr/bin/python3 when there is one (its numpy, pytest and nbconvert are the packages
# scripts/setup.sh installs); -DPython3_EXECUTABLE=... chooses another.
option(SMC_PYTHON "Build the Python module smc_depth (pybind11)" ON)
if(SMC_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the module smc_depth and its tests")
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-semantic-interposition>)
endif()

# Repository root, for tests that read scenarios/, models/ and reference/.
set(SMC_SOURCE_ROOT ${PROJECT_SOURCE_DIR})

include(cmake/SmcTargets.cmake)

enable_testing()
include(GoogleTest)

# SMC_TEST_OPTIMISATION: the optimisation flag of the test programs' own sources in Release
# builds. They assert on what the stages compute; the stages they link keep -O3. -O1 took a
# quarter to a third less compile time than -O3 on these GoogleTest sources, and -O0 a fifth
# less again than -O1 on runner_test's unity translation units, while ctest runs as fast
# (the time is in the stages; docs/building.md). Empty: compiled like the stages.
set(SMC_TEST_OPTIMISATION -O0 CACHE STRING "Optimisation flag of the test programs' sources (Release)")

# SMC_REPORT_OPTIMISATION: the optimisation flag, in Release builds, of the code that reads
# scenarios and writes reports (smc_scenario, smc_runner, smc_repro's main.cc): it runs once
# per report, in milliseconds, and -O1 compiles it in a third less time than -O3 (docs/building.md,
# item 6). The stages that compute keep -O3. Empty: compiled like the stages.
set(SMC_REPORT_OPTIMISATION -O1 CACHE STRING "Optimisation flag of the scenario and report code (Release)")

# SMC_UNITY: unity builds (CMake's UNITY_BUILD): up to SMC_UNITY_BATCH sources are compiled as
# one translation unit, so GoogleTest, Eigen, JSON and YAML are parsed, and their inline
# functions compiled, once per batch instead of once per file (docs/building.md). For the test
# programs (smc_add_test), smc_scenario, smc_runner (in named groups) and the stages (smc_ensemble
# and smc_periscope in batches of 5); a source whose compile time is its own stays alone
# (dense_decompositions.cc, utkin.cc, simulate.cc: touching it recompiles it only). The stages
# that the lead or another issue owns (render, report) and smc_models are file by file.
# OFF: every source is its own translation unit.
option(SMC_UNITY "Unity builds of the test programs, the scenario and report code and the light stages" ON)
set(SMC_UNITY_BATCH 8 CACHE STRING "Sources per unity translation unit (SMC_UNITY)")
# smc_unity(target [batch]): a unity build of `target` when SMC_UNITY.
function(smc_unity target)
  if(SMC_UNITY)
    set(batch ${SMC_UNITY_BATCH})
    if(ARGC GREATER 1)
      set(batch ${ARGV1})
    endif()
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()

# Every test runs in a scratch folder of the build tree, never in the source tree: a test that
# writes a relative path, or a regression that falls back to the default reports/, cannot touch
# the repository (docs/building.md, "Tests").
set(SMC_TEST_SCRATCH ${PROJECT_BINARY_DIR}/test-scratch)
file(MAKE_DIRECTORY ${SMC_TEST_SCRATCH})

# One line per test executable: smc_add_test(name source... LIBS lib...)
function(smc_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  smc_unity(${name})
  if(SMC_TEST_OPTIMISATION)
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:${SMC_TEST_OPTIMISATION}>)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
  # SMC_NO_STORE: no test reads or fills the build's result store (a test of the store names
  # its own with --store).
  gtest_discover_tests(${name} WORKING_DIRECTORY ${SMC_TEST_SCRATCH} DISCOVERY_TIMEOUT 60
                       TEST_PREFIX "${name}." PROPERTIES ENVIRONMENT SMC_NO_STORE=1)
endfunction()

add_subdirectory(models)
add_subdirectory(pipeline)
add_subdirectory(tests)
if(SMC_PYTHON)
  add_subdirectory(python)
endif()
option(SMC_FUZZ "libFuzzer harnesses (clang; make fuzz)" OFF)
if(SMC_FUZZ)
  add_subdirectory(fuzz)
endif()

smc_apply_target_defaults(${PROJECT_SOURCE_DIR})
include(cmake/SmcInstall.cmake)
