add_library(smc_common input_error.cc data_file.cc address_space.cc strict_yaml.cc yaml_limits.cc
            resource_bounds.cc progress.cc content_digest.cc input_log.cc file_watch.cc
            cancellation.cc
            dense_decompositions.cc)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)  # SHA-256 (content_digest.cc)
target_link_libraries(smc_common PUBLIC yaml-cpp Eigen3::Eigen PkgConfig::NETTLE)
# The small sources as one unity translation unit (SMC_UNITY); the explicit instantiations of
# the dense decompositions stay alone (their own 15 s, the longest compile of the stage).
smc_unity(smc_common)
set_source_files_properties(dense_decompositions.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
