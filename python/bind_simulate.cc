// smc_depth.simulate and Simulation: the closed loop of pipeline/simulate/simulate.h
// (Eq. 169-173 under the laws of Eq. 186-203, Dormand-Prince 4(5)).
#include <pybind11/stl.h>

#include <cstdio>
#include <utility>

#include "pipeline/simulate/simulate.h"
#include "python/bind_support.h"
#include "python/bindings.h"
#include "python/interrupt.h"

namespace smc::py_binding {
namespace {

// The result as NumPy arrays (each sample column moved out of the stage's vectors, no copy).
struct Simulation {
  std::string status, message;
  double t_stopped = 0.0;
  long steps = 0, rhs_evaluations = 0;
  int controls = 0;
  py::array_t<double> t, w, q, theta, z, x_e, z_cmd, delta_bow, delta_stern, F_d, M_d;
  py::object zI, F_d_filtered, M_d_filtered;  // None when the run has no integral / filter
  py::array_t<double> sigma;                  // samples x controls (0 columns for state feedback)
  py::array_t<double> final_state;            // [w, q, theta, z, x_e, zI, F_d_f, M_d_f]
  bool reached_end = false;
  bool ok() const { return reached_end; }
};

Simulation ToPython(sim::SimulationResult&& r, const sim::Problem& p) {
  Simulation s;
  s.status = sim::ToString(r.status);
  s.reached_end = r.ok();
  s.message = std::move(r.message);
  s.t_stopped = r.t_stopped_s;
  s.steps = r.steps;
  s.rhs_evaluations = r.rhs_evaluations;
  s.controls = p.law.controls();
  sim::Samples& x = r.samples;
  const std::size_t n = x.size();
  const bool sliding = p.law.family == LawFamily::kSlidingMode;
  const int m = sliding ? p.law.controls() : 0;
  s.sigma = py::array_t<double>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(m)});
  auto sig = s.sigma.mutable_unchecked<2>();
  for (int j = 0; j < m; ++j)
    for (std::size_t k = 0; k < n; ++k) sig(k, j) = x.sigma[j][k];
  s.t = ToArray(std::move(x.t_s));
  s.w = ToArray(std::move(x.w_ft_s));
  s.q = ToArray(std::move(x.q_rad_s));
  s.theta = ToArray(std::move(x.theta_rad));
  s.z = ToArray(std::move(x.z_ft));
  s.x_e = ToArray(std::move(x.x_e_ft));
  s.z_cmd = ToArray(std::move(x.z_cmd_ft));
  s.delta_bow = ToArray(std::move(x.delta_bow_rad));
  s.delta_stern = ToArray(std::move(x.delta_stern_rad));
  s.F_d = ToArray(std::move(x.F_d_ft_s2));
  s.M_d = ToArray(std::move(x.M_d_rad_s2));
  s.zI = p.has_integral() ? py::object(ToArray(std::move(x.z_integral_ft_s))) : py::object(py::none());
  s.F_d_filtered = p.has_filter() ? py::object(ToArray(std::move(x.F_d_filtered_ft_s2))) : py::object(py::none());
  s.M_d_filtered = p.has_filter() ? py::object(ToArray(std::move(x.M_d_filtered_rad_s2))) : py::object(py::none());
  s.final_state = ToArray(std::vector<double>(r.final_state.begin(), r.final_state.end()));
  return s;
}

// The Python argument an IntegratorOptions message is about (it names the field).
std::string OptionKey(const std::string& why) {
  static const std::pair<const char*, const char*> names[] = {
      {"t_end_s", "t_end"},         {"sample_dt_s", "sample_dt"}, {"rtol", "rtol"},
      {"atol", "atol"},             {"initial_step_s", "initial_step"}, {"max_steps", "max_steps"},
      {"max_step_s", "max_step"},   {"min_step_relative", "min_step_relative"}};
  for (const auto& [field, arg] : names)
    if (why.find(field) != std::string::npos) return arg;
  return "options";
}

std::vector<sim::DepthCommand> Commands(const py::handle& z_cmd, const py::object& schedule) {
  if (schedule.is_none()) return {sim::DepthCommand{0.0, Finite(z_cmd, "z_cmd")}};
  const Eigen::MatrixXd s = Matrix(schedule, "depth_commands", -1, 2);
  std::vector<sim::DepthCommand> out;
  for (Eigen::Index i = 0; i < s.rows(); ++i) out.push_back({s(i, 0), s(i, 1)});
  return out;
}

void BindSimulationClass(py::module_& m) {
  py::class_<Simulation>(m, "Simulation", R"doc(
One closed-loop run on the output grid (k * sample_dt up to the end of the run).
Columns (float64, one entry per sample): t (s), w (ft/s), q (rad/s), theta (rad), z (ft, down),
x_e (ft), z_cmd (ft), delta_bow and delta_stern (rad, the clipped plane commands), F_d, M_d
(the disturbance), zI (with an integral law), sigma (samples x controls). states and planes
stack the columns. status is the stage's name of how the run ended ('ok', or the failure:
a non-finite state, pitch past 90 deg, a step-size collapse, too many steps; sim::ToString),
ok is True when it reached t_end, message says what and when; the samples run to t_stopped.)doc")
      .def_readonly("status", &Simulation::status)
      .def_readonly("message", &Simulation::message)
      .def_property_readonly("ok", &Simulation::ok)
      .def_readonly("t_stopped", &Simulation::t_stopped)
      .def_readonly("steps", &Simulation::steps)
      .def_readonly("rhs_evaluations", &Simulation::rhs_evaluations)
      .def_readonly("t", &Simulation::t)
      .def_readonly("w", &Simulation::w)
      .def_readonly("q", &Simulation::q)
      .def_readonly("theta", &Simulation::theta)
      .def_readonly("z", &Simulation::z)
      .def_readonly("x_e", &Simulation::x_e)
      .def_readonly("z_cmd", &Simulation::z_cmd)
      .def_readonly("delta_bow", &Simulation::delta_bow)
      .def_readonly("delta_stern", &Simulation::delta_stern)
      .def_readonly("F_d", &Simulation::F_d)
      .def_readonly("M_d", &Simulation::M_d)
      .def_readonly("zI", &Simulation::zI)
      .def_readonly("F_d_filtered", &Simulation::F_d_filtered)
      .def_readonly("M_d_filtered", &Simulation::M_d_filtered)
      .def_readonly("sigma", &Simulation::sigma)
      .def_readonly("final_state", &Simulation::final_state,
                    "[w, q, theta, z, x_e, zI, F_d_f, M_d_f] at t_stopped")
      .def_property_readonly(
          "states",
          [](const Simulation& s) {
            return py::module_::import("numpy").attr("column_stack")(py::make_tuple(s.w, s.q, s.theta, s.z, s.x_e));
          },
          "samples x 5: [w, q, theta, z, x_e] (a copy)")
      .def_property_readonly(
          "planes",
          [](const Simulation& s) {
            return py::module_::import("numpy").attr("column_stack")(py::make_tuple(s.delta_bow, s.delta_stern));
          },
          "samples x 2: [delta_bow, delta_stern] (a copy)")
      .def("__len__", [](const Simulation& s) { return s.t.size(); })
      .def("__repr__", [](const Simulation& s) {
        char buf[256];
        const py::ssize_t n = s.t.size();
        if (n == 0) return "Simulation(" + s.status + ": " + s.message + ")";
        const auto z = s.z.unchecked<1>(), th = s.theta.unchecked<1>();
        std::snprintf(buf, sizeof buf, "%zd samples to t = %.6g s, %ld steps; at the end z = %.6g ft, theta = %.6g rad",
                      static_cast<std::ptrdiff_t>(n), s.t_stopped, s.steps, z(n - 1), th(n - 1));
        return "Simulation(" + s.status + ": " + s.message + " " + buf + ")";
      });
}

}  // namespace

void BindSimulate(py::module_& m) {
  BindSimulationClass(m);
  m.def(
      "simulate",
      [](const SuboffModel& model, const Law& law, const py::handle& disturbance, const py::handle& t_end,
         const py::handle& z_cmd, const py::object& depth_commands, const py::object& initial_state,
         const py::handle& initial_integral, const py::object& sigma_offset, const py::object& disturbance_gain,
         const py::object& filter_cutoff, const py::handle& sample_dt, const py::handle& rtol,
         const py::handle& atol, const py::handle& initial_step, const py::handle& max_step, long max_steps) {
        sim::Problem p;
        p.model = model;
        p.law = law.law;
        const Eigen::VectorXd d = Vector(disturbance, "disturbance", 2);
        p.disturbance = std::make_shared<sim::ConstantDisturbance>(d[0], d[1]);
        p.depth_commands = Commands(z_cmd, depth_commands);
        if (!initial_state.is_none()) {
          const Eigen::VectorXd x0 = Vector(initial_state, "initial_state", kPlantStates);
          for (int i = 0; i < kPlantStates; ++i) p.initial_plant[i] = x0[i];
        }
        p.initial_integral_ft_s = Finite(initial_integral, "initial_integral");
        const int controls = law.law.controls();
        if (!sigma_offset.is_none() && !disturbance_gain.is_none())
          ThrowInput("sigma_offset", "either sigma_offset (Eq. 189-190) or disturbance_gain (Eq. 191-193)");
        if (!sigma_offset.is_none()) {
          p.feedforward.kind = sim::FeedforwardKind::kConstantOffset;
          p.feedforward.sigma_offset = Vector(sigma_offset, "sigma_offset", controls);
        } else if (!disturbance_gain.is_none()) {
          p.feedforward.gain = Matrix(disturbance_gain, "disturbance_gain", controls, 2);
          p.feedforward.kind = sim::FeedforwardKind::kDisturbanceGain;
          if (!filter_cutoff.is_none()) {
            p.feedforward.kind = sim::FeedforwardKind::kFilteredDisturbanceGain;
            p.feedforward.cutoff_rad_s = Finite(filter_cutoff, "filter_cutoff");
          }
        } else if (!filter_cutoff.is_none()) {
          ThrowInput("filter_cutoff", "a disturbance_gain to filter (Eq. 222-227)");
        }
        sim::IntegratorOptions o;
        o.t_end_s = Finite(t_end, "t_end");
        o.sample_dt_s = Finite(sample_dt, "sample_dt");
        o.rtol = Finite(rtol, "rtol");
        o.atol = Finite(atol, "atol");
        o.initial_step_s = Finite(initial_step, "initial_step");
        o.max_step_s = Finite(max_step, "max_step");
        o.max_steps = max_steps;
        if (const std::string why = o.Validate(); !why.empty()) ThrowInput(OptionKey(why), why);
        if (const std::string why = sim::ValidateProblem(p); !why.empty()) ThrowInput("law", why);
        sim::SimulationResult r = Released([&] { return sim::Simulate(p, o); });
        return ToPython(std::move(r), p);
      },
      py::arg("model"), py::arg("law"), py::arg("disturbance") = py::make_tuple(0.0, 0.0),
      py::arg("t_end") = 1000.0, py::kw_only(), py::arg("z_cmd") = 0.0, py::arg("depth_commands") = py::none(),
      py::arg("initial_state") = py::none(), py::arg("initial_integral") = 0.0, py::arg("sigma_offset") = py::none(),
      py::arg("disturbance_gain") = py::none(), py::arg("filter_cutoff") = py::none(), py::arg("sample_dt") = 0.5,
      py::arg("rtol") = 1e-6, py::arg("atol") = 1e-8, py::arg("initial_step") = 1e-2, py::arg("max_step") = 0.0,
      py::arg("max_steps") = 1000000,
      R"doc(Simulates the nonlinear vertical-plane closed loop (Eq. 169-173; with two planes
Eq. 204-208) under `law` from t = 0 to t_end (s), Dormand-Prince 4(5) with rtol/atol
(Boost.Odeint, the stage of the command line), sampled every sample_dt.
  disturbance      (F_d ft/s^2, M_d rad/s^2), constant, entering as F_d cos(theta), M_d cos(theta)
  z_cmd            the commanded depth (ft); depth_commands: rows (t_start, z_cmd) instead
  initial_state    [w, q, theta, z, x_e] at t = 0 (zeros by default); initial_integral: zI(0)
  sigma_offset     the SIMO nonlinear feedforward S_f inside the surfaces (Eq. 189-190)
  disturbance_gain G (controls x 2): offset G [F_d; M_d] (Eq. 191-193); with filter_cutoff
                   w_co the disturbance is low-passed first (Eq. 222-227)
Runs with the GIL released; Ctrl-C stops it (KeyboardInterrupt). A numerical failure is
the result's status and message (the samples up to it are kept), never an exception.)doc");
}

}  // namespace smc::py_binding
