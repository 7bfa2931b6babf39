#include "pipeline/diagram/loop_diagram.h"

#include <sstream>

#include "pipeline/periscope/trim_wave_disturbance.h"
#include "pipeline/common/number_text.h"

namespace smc::diagram {
namespace {

using sim::FeedforwardKind;


// Which part of the chapter the law belongs to, for the equation numbers.
struct Variant {
  bool mimo = false;        // two controls [bow, stern] (Eq. 204-234), else stern only
  bool sliding = true;      // sliding mode, else state feedback (Chapter IV, rebuilt)
  bool integral = false;
  FeedforwardKind feedforward = FeedforwardKind::kNone;
};

Variant VariantOf(const sim::Problem& p) {
  return {p.law.controls() == 2, p.law.family == LawFamily::kSlidingMode, p.has_integral(),
          p.feedforward.kind};
}

struct Equations {
  std::string plant, surface, law, limit, integral, feedforward, filter;
};

Equations EquationsOf(const Variant& v) {
  Equations e;
  const bool ff = v.feedforward != FeedforwardKind::kNone;
  if (!v.mimo) {
    e.plant = "Eq. 169-173";
    e.integral = "Eq. 194";
    e.surface = v.integral ? "Eq. 195, 201" : ff ? "Eq. 189" : "Eq. 186";
    e.law = v.integral ? "Eq. 196, 202" : "Eq. 187";
    e.limit = v.integral ? "Eq. 197, 203" : "Eq. 188";
    e.feedforward = v.feedforward == FeedforwardKind::kConstantOffset ? "Eq. 190" : "Eq. 191-193";
  } else {
    e.plant = "Eq. 204-208";
    e.integral = "Eq. 230";
    e.surface = v.integral ? "Eq. 230-231" : ff ? "Eq. 222" : "Eq. 209-210";
    e.law = v.integral ? "Eq. 230-231" : ff ? "Eq. 225-226" : "Eq. 211-212";
    e.limit = v.integral ? "Eq. 232" : ff ? "Eq. 227" : "Eq. 213-214";
    e.feedforward = "Eq. 223-224";
    e.filter = "text of Eq. 225-227";
  }
  if (!v.sliding) e.law = "Chapter IV, rebuilt";
  return e;
}

std::string PlanesLabel(const ControlLaw& law) {
  std::string s;
  for (int j = 0; j < law.controls(); ++j) {
    if (j) s += ", ";
    s += law.planes[j] == kBow ? "δ_b" : "δ_s";
  }
  return s + " (rad)";
}

std::string CommandMath(const std::vector<sim::DepthCommand>& commands) {
  std::string s = "x_cmd = [0, 0, 0, z_cmd]\nz_cmd = " + Num(commands.front().z_cmd_ft, 4) + " ft";
  for (std::size_t i = 1; i < commands.size(); ++i)
    s += ", " + Num(commands[i].z_cmd_ft, 4) + " ft from t = " + Num(commands[i].t_start_s, 4) +
         " s";
  return s;
}

class Builder {
 public:
  explicit Builder(LoopDiagram* d) : d_(d) {}
  void Add(std::string id, BlockShape shape, std::string title, std::string math,
           std::string equations, std::string simulink) {
    d_->blocks.push_back({std::move(id), shape, std::move(title), std::move(math),
                          std::move(equations), std::move(simulink)});
  }
  void Wire(std::string from, std::string to, std::string label, bool feedback = false) {
    d_->signals.push_back({std::move(from), std::move(to), std::move(label), feedback, false});
  }
  void Main(std::string from, std::string to, std::string label) {
    d_->signals.push_back({std::move(from), std::move(to), std::move(label), false, true});
  }

 private:
  LoopDiagram* d_;
};

constexpr const char* kStateLabel = "x = [w, q, θ, z] (ft/s, rad/s, rad, ft)";
constexpr const char* kDisturbanceLabel = "F_d (ft/s²), M_d (rad/s²)";
constexpr const char* kLawBlock = "Sliding mode Control Law";

// The disturbance blocks; returns the id of the block whose output is [F_d, M_d].
std::string AddDisturbance(const sim::Problem& p, Builder& b) {
  const sim::DisturbanceSource* src = p.disturbance.get();
  if (const auto* c = dynamic_cast<const sim::ConstantDisturbance*>(src)) {
    b.Add("disturbance", BlockShape::kSource, "Constant disturbance",
          "F_d = " + Num(c->value()(0), 4) + " ft/s², M_d = " + Num(c->value()(1), 4) + " rad/s²",
          "Eq. 169-170", "");
    return "disturbance";
  }
  const auto* tw = dynamic_cast<const periscope::TrimWaveDisturbance*>(src);
  if (!tw) {
    b.Add("disturbance", BlockShape::kSource, "Disturbance", "[F_d, M_d](t, x)", "", "");
    return "disturbance";
  }
  const Eigen::Vector2d trim = tw->trim_force_moment();
  const double lever_ft = p.model.trim_shift_lever_ft;
  b.Add("trim", BlockShape::kSource, "Trim (Chapter IV, rebuilt)",
        "H = " + Num(trim(0) / 1000.0, 4) + " klb heavy, F = " +
            (lever_ft != 0.0 ? Num(trim(1) / (1000.0 * lever_ft), 4) : std::string("0")) +
            " klb aft",
        "docs/rebuilt.md", "trim control");
  b.Wire("trim", "loads", "Z_t (lb), M_t (lb·ft)");
  const bool waves = tw->waves() != nullptr;
  if (waves && tw->scales().first_order != 0.0) {
    b.Add("waves", BlockShape::kBox, "First-order wave forces (Chapter III, rebuilt)",
          "a · [Z_w, M_w](t, z, θ), a = " + Num(tw->scales().first_order, 4), "docs/rebuilt.md",
          "Wave Forces");
    b.Wire("state", "waves", "z (ft), θ (rad)", true);
    b.Wire("waves", "loads", "Z_w (lb), M_w (lb·ft)");
  }
  if (waves && tw->scales().suction != 0.0) {
    const bool slow = tw->waves()->options().slowly_varying_suction;
    b.Add(
        "suction", BlockShape::kBox,
        std::string("Second-order suction force") + (slow ? ", mean and slowly varying" : ", mean"),
        "b · [Z_s, M_s](t, z, θ), b = " + Num(tw->scales().suction, 4), "docs/rebuilt.md",
        "Wave Forces");
    b.Wire("state", "suction", "z (ft), θ (rad)", true);
    b.Wire("suction", "loads", "Z_s (lb), M_s (lb·ft)");
  }
  b.Add("loads", BlockShape::kBox, "Loads to accelerations",
        "[F_d, M_d] = M⁻¹ Σ [Z, M]", "docs/rebuilt.md", "Sum");
  return "loads";
}

// The offset inside the surfaces (sliding mode) or added to u (state feedback).
void AddFeedforward(const sim::Problem& p, const Equations& eq, const std::string& d_source,
                    Builder& b) {
  const sim::Feedforward& ff = p.feedforward;
  const std::string into = p.law.family == LawFamily::kSlidingMode ? "surface" : "control_sum";
  switch (ff.kind) {
    case FeedforwardKind::kNone:
      return;
    case FeedforwardKind::kConstantOffset:
      b.Add("feedforward", BlockShape::kSource, "Feedforward (steady state)",
            "S_f from the nonlinear steady state", eq.feedforward, "");
      b.Wire("feedforward", into, "S_f");
      return;
    case FeedforwardKind::kDisturbanceGain:
      b.Add("feedforward", BlockShape::kBox, "Feedforward gain", "G [F_d, M_d]ᵀ", eq.feedforward, "");
      b.Wire(d_source, "feedforward", kDisturbanceLabel, true);
      b.Wire("feedforward", into, into == "surface" ? "G d" : "u_ff (rad)", true);
      return;
    case FeedforwardKind::kFilteredDisturbanceGain:
      b.Add("filter", BlockShape::kBox, "Low-pass filter",
            "d_f' = ω_co (d - d_f), ω_co = " + Num(ff.cutoff_rad_s, 4) + " rad/s", eq.filter, "");
      b.Wire(d_source, "filter", kDisturbanceLabel, true);
      b.Add("feedforward", BlockShape::kBox, "Feedforward gain", "G d_f", eq.feedforward, "");
      b.Wire("filter", "feedforward", "F_d,f (ft/s²), M_d,f (rad/s²)", true);
      b.Wire("feedforward", into, into == "surface" ? "G d_f" : "u_ff (rad)", true);
      return;
  }
}

void AddController(const sim::Problem& p, const Equations& eq, Builder& b) {
  const ControlLaw& law = p.law;
  const bool sliding = law.family == LawFamily::kSlidingMode;
  const char* simulink = sliding ? kLawBlock : "";
  b.Add("error", BlockShape::kJunction, "Error sum", "e = x - x_cmd", "", "Sum");
  b.Main("command", "error", "z_cmd (ft)");
  b.Wire("state", "error", kStateLabel, true);
  std::string e_label = "e";
  if (p.has_integral()) {
    b.Add("integral", BlockShape::kBox, "Integral state", "zI' = z - z_cmd", eq.integral, simulink);
    b.Main("error", "integral", "z - z_cmd (ft)");
    e_label = "e, zI (ft·s)";
  }
  const std::string e_from = p.has_integral() ? "integral" : "error";
  std::string phi;
  for (int j = 0; j < law.controls(); ++j) phi += (j ? ", " : "") + Num(law.phi(j), 4);
  if (sliding) {
    b.Add("surface", BlockShape::kBox, law.controls() == 2 ? "Sliding surfaces" : "Sliding surface",
          p.feedforward.kind == FeedforwardKind::kNone ? "σ = Sᵀ e" : "σ = Sᵀ e + offset",
          eq.surface, simulink);
    b.Wire(e_from, "surface", e_label);
    b.Add("boundary_layer", BlockShape::kLimit, "Boundary layer", "satsign(σ / φ), φ = " + phi,
          "Eq. 147-148", simulink);
    b.Wire("surface", "boundary_layer", "σ");
    b.Add("switching", BlockShape::kBox, "Switching term", "Ks diag(η) satsign(σ / φ)", eq.law,
          simulink);
    b.Wire("boundary_layer", "switching", "sat (1)");
  }
  b.Add("linear", BlockShape::kBox, "Linear feedback", "K e", eq.law, simulink);
  b.Main(e_from, "linear", e_label);
  b.Add("control_sum", BlockShape::kJunction, "Control sum", sliding ? "u = K e + Ks diag(η) satsign(σ/φ)" : "u = K e",
        eq.law, simulink);
  b.Main("linear", "control_sum", "K e (rad)");
  if (sliding) b.Wire("switching", "control_sum", "Ks η satsign (rad)");
  b.Add("limit", BlockShape::kLimit, "Plane limit", "|δ| ≤ " + Num(law.delta_max_rad, 4) + " rad",
        eq.limit, "delta");
  b.Main("control_sum", "limit", "u (rad)");
}

}  // namespace

const Block* LoopDiagram::Find(const std::string& id) const {
  for (const Block& b : blocks)
    if (b.id == id) return &b;
  return nullptr;
}

std::vector<std::string> LoopDiagram::BlockIds() const {
  std::vector<std::string> ids;
  for (const Block& b : blocks) ids.push_back(b.id);
  return ids;
}

LoopDiagram DescribeLoop(const sim::Problem& p) {
  const Variant v = VariantOf(p);
  const Equations eq = EquationsOf(v);
  LoopDiagram d;
  d.name = std::string(v.mimo ? "bow-and-stern-plane " : "stern-plane ") +
           (v.sliding ? "sliding mode" : "full-state feedback") +
           (v.integral ? ", integral" : "") +
           (v.feedforward == FeedforwardKind::kNone ? "" : ", feedforward");
  Builder b(&d);
  b.Add("command", BlockShape::kSource, "Commanded state", CommandMath(p.depth_commands), "",
        "Commanded State");
  AddController(p, eq, b);
  b.Add("plant", BlockShape::kPlant, "Nonlinear vertical-plane dynamics",
        "w, q, θ, z, x_e (w' q' with F_d cos θ, M_d cos θ)", eq.plant,
        "sub dynamics, Integrator (state)");
  b.Main("limit", "plant", PlanesLabel(p.law));
  b.Add("state", BlockShape::kBranch, "State", "x", "", "");
  b.Main("plant", "state", "x");
  const std::string d_source = AddDisturbance(p, b);
  b.Wire(d_source, "plant", kDisturbanceLabel);
  d.columns.push_back({d_source, "plant"});
  AddFeedforward(p, eq, d_source, b);
  return d;
}

}  // namespace smc::diagram
