#pragma once
// The section of a `kind: block_diagram` scenario (Figures 27 and 34; format in
// scenarios/README.md), parsed strictly at load time:
//
//   diagram:
//     figure: 27                 # file stem figure27 (a positive integer)
//     title: "Figure 27. ..."    # the thesis caption
//     of: figure28.yaml          # the scenario whose loop is drawn (kind simulation or
//                                #   approach), relative to this file, loaded strictly
//     run: 3                     # optional (simulation only): which of its runs.cases, from 0
//
// The drawn loop is the sim::Problem that scenario's own stage builds for that run, so the
// figure shows what runs there and nothing else.
#include <memory>
#include <string>

#include "pipeline/scenario/kind.h"

namespace smc::scenario {

struct DiagramSpec {
  static constexpr Kind kKind = Kind::kBlockDiagram;
  int figure = 0;
  std::string title;
  std::string of_file;             // resolved path
  int run = 0;
  std::shared_ptr<const Scenario> of;  // the drawn scenario, loaded (and checked) at load time
};

// Throws InputError (file, key, line, expectation) on any defect, including one of the drawn
// scenario (its own file and key) and a run index outside its cases.
template <>
DiagramSpec ParseSpec<DiagramSpec>(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
