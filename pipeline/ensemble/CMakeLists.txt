add_library(smc_ensemble member_stream.cc member_plant.cc member_metrics.cc statistics.cc
            ensemble.cc aggregate.cc member_json.cc shards.cc mpi_members.cc)
target_link_libraries(smc_ensemble PUBLIC smc_simulate smc_design smc_steady_state smc_models
                      nlohmann_json::nlohmann_json Threads::Threads)
# MPI (Debian openmpi-bin, libopenmpi-dev; scripts/setup.sh): ranks split the members.
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(smc_ensemble PUBLIC MPI::MPI_CXX)
