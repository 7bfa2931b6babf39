# Every *_test.cc here is one test program linked against the runner (tests/CMakeLists.txt);
# they run smc_repro as a process and check its exit status, stderr and what it wrote.
smc_add_runner_tests()
