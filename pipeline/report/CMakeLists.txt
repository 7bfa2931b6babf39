add_library(smc_report provenance.cc git_state.cc report_dir.cc report_marker.cc atomic_fs.cc owned_temporary.cc markdown.cc
            matrix_json.cc samples_csv.cc)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)  # SHA-1 of blobs (git_state.cc)
# matrix_json.h, samples_csv.h: matrices as JSON and a run's samples as CSV, numbers as the tables
# print them (compare/cells.h).
target_link_libraries(smc_report PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen smc_simulate
                      PRIVATE smc_compare Ceres::ceres yaml-cpp PkgConfig::NETTLE)
target_compile_definitions(smc_report PRIVATE SMC_SOURCE_ROOT="${SMC_SOURCE_ROOT}"
                           SMC_PROVENANCE_RECORDS="${CMAKE_BINARY_DIR}/provenance")

# Provenance recorded by the build, read by the binary (no subprocess per run):
# HEAD's tree, re-recorded when HEAD moves, and the Debian package versions,
# re-recorded when the dpkg database changes.
set(records ${CMAKE_BINARY_DIR}/provenance)
execute_process(COMMAND git -C ${SMC_SOURCE_ROOT} rev-parse --absolute-git-dir
                OUTPUT_VARIABLE git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(head_files)
foreach(f ${git_dir}/HEAD ${git_dir}/logs/HEAD)
  if(git_dir AND EXISTS ${f})
    list(APPEND head_files ${f})
  endif()
endforeach()
add_custom_command(OUTPUT ${records}/head_tree.txt
  COMMAND ${CMAKE_COMMAND} -DROOT=${SMC_SOURCE_ROOT} -DOUT=${records}/head_tree.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/record_git_tree.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/record_git_tree.cmake ${head_files}
  COMMENT "Recording HEAD's tree for the reports' provenance" VERBATIM)
set(dpkg_status)
if(EXISTS /var/lib/dpkg/status)
  set(dpkg_status /var/lib/dpkg/status)
endif()
set(packages libyaml-cpp-dev libslicot-dev libnlopt-cxx-dev libosmesa6-dev libfreetype-dev
             libpng-dev libcli11-dev)
add_custom_command(OUTPUT ${records}/libraries.txt
  COMMAND ${CMAKE_COMMAND} -DOUT=${records}/libraries.txt "-DPACKAGES=${packages}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/record_libraries.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/record_libraries.cmake ${dpkg_status}
  COMMENT "Recording library versions for the reports' provenance" VERBATIM)
add_custom_target(smc_provenance_records DEPENDS ${records}/head_tree.txt ${records}/libraries.txt)
add_dependencies(smc_report smc_provenance_records)
