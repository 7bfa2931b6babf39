# Install rules and the exported CMake package SmcDepthControl: the model, the design,
# steady-state and simulation stages (and what they stand on) as namespaced targets
#   smc::design  smc::steady_state  smc::simulate  smc::models  smc::control  smc::common
# (smc::headers carries the include root and C++20), their headers under
# include/smc_depth_control/ (included as "pipeline/<stage>/x.h" like in this repository)
# and the model data under share/smc_depth_control/models/. Use:
#   find_package(SmcDepthControl REQUIRED)
#   target_link_libraries(app PRIVATE smc::simulate smc::steady_state smc::design)
# examples/ shows one; the ctest example_install builds it against an installed copy.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(smc_exported_stages common models control design steady_state simulate)
set(smc_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/SmcDepthControl)
set(SMC_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/smc_depth_control)

set(smc_exported_targets smc_headers)
foreach(stage IN LISTS smc_exported_stages)
  set_target_properties(smc_${stage} PROPERTIES EXPORT_NAME ${stage})
  add_library(smc::${stage} ALIAS smc_${stage})
  list(APPEND smc_exported_targets smc_${stage})
  if(stage STREQUAL "models")
    set(header_dir models)
  else()
    set(header_dir pipeline/${stage})
  endif()
  # The report forms and comparisons (smc_design_forms, smc_steady_state_forms) stay out.
  install(DIRECTORY ${header_dir}/ DESTINATION include/smc_depth_control/${header_dir}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "*_report.h" EXCLUDE PATTERN "comparison.h" EXCLUDE
          PATTERN "law_comparison.h" EXCLUDE PATTERN "case_audit.h" EXCLUDE)
endforeach()
add_library(smc::headers ALIAS smc_headers)

install(TARGETS ${smc_exported_targets} EXPORT SmcDepthControlTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT SmcDepthControlTargets NAMESPACE smc:: DESTINATION ${smc_package_dir})
install(FILES models/suboff_6kt.yaml DESTINATION ${SMC_INSTALL_DATADIR}/models)

configure_package_config_file(cmake/SmcDepthControlConfig.cmake.in
  ${PROJECT_BINARY_DIR}/SmcDepthControlConfig.cmake
  INSTALL_DESTINATION ${smc_package_dir}
  PATH_VARS SMC_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/SmcDepthControlConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/SmcDepthControlConfig.cmake
              ${PROJECT_BINARY_DIR}/SmcDepthControlConfigVersion.cmake
        DESTINATION ${smc_package_dir})

add_test(NAME example_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/settle_depth
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/example_install
                 -DGENERATOR=${CMAKE_GENERATOR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 "-DPYTHON=$<$<BOOL:${SMC_PYTHON}>:${Python3_EXECUTABLE}>"
                 "-DPYTHON_SITE=$<$<BOOL:${SMC_PYTHON}>:${SMC_PYTHON_INSTALL_DIR}>"
                 -P ${PROJECT_SOURCE_DIR}/cmake/ExampleInstallTest.cmake)
set_tests_properties(example_install PROPERTIES TIMEOUT 600)
