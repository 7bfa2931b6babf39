# Every *_test.cc here is one test program linked against the runner (tests/CMakeLists.txt);
# they run smc_repro as a process and check its exit status, stderr and what it wrote.
smc_add_runner_tests()
# The Makefile's `run` target (README.md, running a scenario), on a stand-in build folder (hermetic).
add_test(NAME make_run_output COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_run_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(make_run_output PROPERTIES ENVIRONMENT SMC_NO_STORE=1)
