# The hostile inputs (README.md, exit status) replayed through smc_repro as a process (in runner_test).
smc_add_runner_tests()
