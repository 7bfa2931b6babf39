#pragma once
// Whole-process timings for make bench (docs/building.md): the wall time a user waits for
// `smc_repro run`, `smc_repro --help` and `make run` when nothing needs building,
// each beside the time measured before the work, on this 2-core machine.
namespace smc::bench {

// Prints one line per command (median and fastest wall time of several runs, the
// target, the time before); returns the number of commands slower than their target.
int RunWholeProcessBench();

}  // namespace smc::bench
