# Usage requirements every target of the project shares, attached to targets (nothing global):
#   smc_headers   the include root (headers are included as "pipeline/<stage>/x.h",
#                 "models/x.h") and C++20; exported as smc::headers
#   smc_warnings  the warning flags, errors when SMC_WERROR; build tree only
# plus, when SMC_PCH, one precompiled header of the heavy third-party headers shared by the
# libraries (smc_pch) and one with GoogleTest added for the tests (smc_test_pch).

add_library(smc_headers INTERFACE)
target_include_directories(smc_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/smc_depth_control>)
target_compile_features(smc_headers INTERFACE cxx_std_20)
set_target_properties(smc_headers PROPERTIES EXPORT_NAME headers)

add_library(smc_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives on std::string concatenation
# (GCC bug 105651) in -O2 builds.
target_compile_options(smc_warnings INTERFACE -Wall -Wextra -Wno-restrict
                       $<$<BOOL:${SMC_WERROR}>:-Werror>)

if(SMC_PCH)
  # Through a precompiled header GCC 12 no longer sees std::string's inlined memcpy as
  # system-header code and reports its false positive (the GCC bug 105651 family).
  # Likewise -Warray-bounds on std::string's memcpy (optimise_design.cc, realisation_spread.cc).
  target_compile_options(smc_warnings INTERFACE -Wno-stringop-overflow -Wno-array-bounds)
  # Headers that most translation units parse (Eigen through every stage header, JSON and
  # YAML through the scenario, report and runner headers): parsed once per build.
  set(smc_pch_headers <algorithm> <array> <cmath> <complex> <functional> <map> <memory>
      <optional> <set> <sstream> <string> <vector> <Eigen/Dense> <nlohmann/json.hpp>
      <yaml-cpp/yaml.h>)
  add_library(smc_pch OBJECT cmake/pch_donor.cc)
  target_link_libraries(smc_pch PRIVATE smc_warnings Eigen3::Eigen nlohmann_json::nlohmann_json
                        yaml-cpp)
  target_precompile_headers(smc_pch PRIVATE ${smc_pch_headers})

  add_library(smc_test_pch OBJECT cmake/pch_donor.cc)
  target_link_libraries(smc_test_pch PRIVATE smc_warnings Eigen3::Eigen
                        nlohmann_json::nlohmann_json yaml-cpp GTest::gtest)
  target_precompile_headers(smc_test_pch PRIVATE ${smc_pch_headers} <gtest/gtest.h>)
endif()

# Gives every target defined under `dir` (recursively) the include root and the warning
# flags, and, for C++ targets under models/, pipeline/ and tests/, the shared precompiled
# header. Called once at the end of the top-level CMakeLists.txt, so that a stage folder's
# CMakeLists.txt stays one add_library and one target_link_libraries.
function(smc_apply_target_defaults dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(t MATCHES "^smc_(headers|warnings|pch|test_pch)$" OR type STREQUAL "UTILITY")
      continue()
    endif()
    if(type STREQUAL "INTERFACE_LIBRARY")
      target_link_libraries(${t} INTERFACE smc_headers)
      continue()
    endif()
    target_link_libraries(${t} PUBLIC smc_headers PRIVATE $<BUILD_INTERFACE:smc_warnings>)
    get_target_property(source_dir ${t} SOURCE_DIR)
    # A plugin (MODULE, position-independent) cannot reuse the non-PIC precompiled header.
    if(SMC_PCH AND NOT type STREQUAL "MODULE_LIBRARY" AND source_dir MATCHES "^${PROJECT_SOURCE_DIR}/(models|pipeline|tests)(/|$)")
      get_target_property(links ${t} LINK_LIBRARIES)
      if(source_dir MATCHES "^${PROJECT_SOURCE_DIR}/tests(/|$)")
        # Only GoogleTest programs: the test header is invalid without GoogleTest's definitions
        # (render_demo and diagram_demo, benchmarks under tests/, parse their headers).
        if("GTest::gtest_main" IN_LIST links)
          target_precompile_headers(${t} REUSE_FROM smc_test_pch)
        endif()
      else()
        target_precompile_headers(${t} REUSE_FROM smc_pch)
      endif()
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    smc_apply_target_defaults(${sub})
  endforeach()
endfunction()
