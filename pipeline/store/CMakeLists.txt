# The result store (store.h), the identity of the code that fills it (code_identity.h) and the
# keys of its results (result_key.h).
add_library(smc_store store.cc code_identity.cc result_key.cc)
target_link_libraries(smc_store PUBLIC smc_common smc_report ${CMAKE_DL_LIBS})
