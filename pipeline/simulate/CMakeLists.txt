add_library(smc_simulate crosscheck.cc feedforward_offsets.cc integrator.cc metrics.cc simulate.cc)
target_link_libraries(smc_simulate PUBLIC smc_control Eigen3::Eigen Boost::headers)
# The small sources as one unity translation unit (SMC_UNITY); simulate.cc, the one that steps
# a run through Boost.Odeint, stays alone, so that touching it recompiles it only.
smc_unity(smc_simulate)
set_source_files_properties(simulate.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
