add_library(smc_ensemble member_stream.cc member_plant.cc member_metrics.cc statistics.cc
            ensemble.cc aggregate.cc member_json.cc shards.cc mpi_members.cc worker_cpu.cc
            bootstrap.cc periscope_members.cc claims.cc ensemble_report.cc claims_report.cc
            ensemble_figures.cc replicate_shard_file.cc shard_run.cc)
target_link_libraries(smc_ensemble PUBLIC smc_report smc_render smc_compare smc_common smc_periscope smc_simulate smc_design smc_steady_state smc_models
                      nlohmann_json::nlohmann_json Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
# MPI (Debian openmpi-bin, libopenmpi-dev; scripts/setup.sh): ranks split the members. Only the
# plugin smc_mpi links OpenMPI; mpi_members.cc loads it with dlopen when an MPI run starts, so
# that no other process pays for loading libmpi and its dependencies (mpi_plugin.h).
find_package(MPI REQUIRED COMPONENTS C)
add_library(smc_mpi MODULE mpi_plugin.cc)
target_link_libraries(smc_mpi PRIVATE MPI::MPI_C)
target_compile_definitions(smc_ensemble PRIVATE SMC_MPI_PLUGIN="$<TARGET_FILE:smc_mpi>")
add_dependencies(smc_ensemble smc_mpi)
# Unity batches of 5 sources (SMC_UNITY): a touched source recompiles its batch only.
smc_unity(smc_ensemble 5)
