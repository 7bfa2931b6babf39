# Issue 22's hostile inputs replayed through smc_repro as a process (in runner_test).
smc_add_runner_tests()
