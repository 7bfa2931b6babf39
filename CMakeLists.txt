cmake_minimum_required(VERSION 3.25)
project(smc_depth_control LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -Wno-restrict: GCC 12 reports false positives on std::string concatenation
# (GCC bug 105651) in -O2 builds.
add_compile_options(-Wall -Wextra -Werror -Wno-restrict)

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

# Repository root, for tests that read scenarios/, models/ and reference/.
set(SMC_SOURCE_ROOT ${CMAKE_SOURCE_DIR})
include_directories(${CMAKE_SOURCE_DIR})

enable_testing()
include(GoogleTest)

# One line per test executable: smc_add_test(name source... LIBS lib...)
function(smc_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       TEST_PREFIX "${name}.")
endfunction()

add_subdirectory(models)
add_subdirectory(pipeline)
add_subdirectory(tests)
