#pragma once
// DIAGRAM stage: the closed loop of one simulation as a block diagram, derived from the very
// sim::Problem the simulator integrates (simulate.h), so that the picture cannot drift from
// what runs. Every block is there because a field of the problem makes it run:
//
//   block id         runs when                                   chapter
//   command          always: x_cmd = [0, 0, 0, z_cmd(t)]          depth_commands
//   error            always: e = x - x_cmd                        Eq. 129 (tracking form)
//   integral         law with 5 states: zI' = z - z_cmd           Eq. 194 / 230
//   surface          sliding mode: sigma = S^T e (+ offset)       Eq. 186, 189, 195, 209-210, 222
//   feedforward      offset S_f, G d or G d_f                     Eq. 189-193 / 222-224
//   filter           kFilteredDisturbanceGain: d_f' = w_co (d - d_f)   (text of Eq. 225-227)
//   boundary_layer   sliding mode: satsign(sigma / phi)          Eq. 147-148
//   switching        sliding mode: Ks diag(eta) satsign(..)      Eq. 149, 187, 196, 211-212
//   linear           always: K e                                  Eq. 149, 187, 196, 211-212
//   control_sum      always: u = K e + switching (+ u_ff)
//   limit            always: |delta| <= delta_max                 Eq. 188, 197, 203, 213-214, 227, 232
//   plant            always: nonlinear vertical plane             Eq. 169-173 / 204-208
//   state            always: the branch point of the measured state x (the feedback's start)
//   disturbance      sim::ConstantDisturbance: [F_d, M_d]         Eq. 169-170
//   trim, waves, suction, loads
//                    periscope::TrimWaveDisturbance: trim H, F; first-order waves (scale a > 0);
//                    suction (scale b > 0); loads -> [F_d, M_d]   docs/rebuilt.md (trim, waves)
//   disturbance      any other source: d(t, x)
//
// Equation numbers are those of the stern-plane (SIMO, one control) or bow-and-stern (MIMO,
// two controls) part of the chapter, by variant. Signals carry their symbols and units; a
// signal with `feedback` set runs against the left-to-right flow: the measured state back to
// the error (drawn below the forward path) and to the wave forces, and the measured
// disturbance through the feedforward into the surfaces.
#include <string>
#include <vector>

#include "pipeline/simulate/simulate.h"

namespace smc::diagram {

enum class BlockShape { kBox, kJunction, kSource, kLimit, kPlant, kBranch };

struct Block {
  std::string id;          // stable name (table above), also the DOT node name
  BlockShape shape = BlockShape::kBox;
  std::string title;       // what it is, in words
  std::string math;        // the relation it computes, in the chapter's symbols
  std::string equations;   // e.g. "Eq. 186"; empty when the chapter has none
  std::string simulink;    // the SIMULINK block of Figures 27 / 34 it stands for
};

struct Signal {
  std::string from, to;    // block ids
  std::string label;       // symbol and unit, e.g. "σ (ft/s)"
  bool feedback = false;   // against the flow: from a later block back to an earlier one
  bool main_path = false;  // on the straight line command -> ... -> plant -> state
};

struct LoopDiagram {
  std::string name;        // e.g. "stern-plane sliding mode, basic"
  std::vector<Block> blocks;    // in left-to-right order of the signal flow
  std::vector<Signal> signals;
  // Blocks drawn in one column, top to bottom (the disturbance above the plant it enters).
  std::vector<std::vector<std::string>> columns;

  const Block* Find(const std::string& id) const;
  bool Has(const std::string& id) const { return Find(id) != nullptr; }
  std::vector<std::string> BlockIds() const;
};

// The loop of `problem` (which ValidateProblem accepts). Pure: the same problem gives the same
// diagram, field for field.
LoopDiagram DescribeLoop(const sim::Problem& problem);

}  // namespace smc::diagram
