# Every *_test.cc here is one test program linked against the runner (tests/CMakeLists.txt).
smc_add_runner_tests()
