# The result store (store.h) and the identity of the code that fills it (code_identity.h).
add_library(smc_store store.cc code_identity.cc)
target_link_libraries(smc_store PUBLIC smc_common smc_report ${CMAKE_DL_LIBS})
