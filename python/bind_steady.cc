// smc_depth.steady_state and eta_crit: pipeline/steady_state/steady_state.h (Eq. 150-184,
// Tables 13-14; docs/steady_states.md).
#include <pybind11/stl.h>

#include <cmath>

#include "pipeline/steady_state/steady_state.h"
#include "python/bind_support.h"
#include "python/bindings.h"
#include "python/interrupt.h"

namespace smc::py_binding {
namespace {

steady::Mode ModeNamed(const std::string& name) {
  if (name == "as_printed") return steady::Mode::kAsPrinted;
  if (name == "consistent") return steady::Mode::kConsistent;
  if (name == "linear") return steady::Mode::kLinear;
  ThrowInput("mode", "one of 'as_printed', 'consistent', 'linear', got '" + name + "'");
}

steady::Request RequestFor(const SuboffModel& model, const Law& law, const py::handle& F_d, const py::handle& M_d,
                           int sign_sigma) {
  const ControlLaw& l = law.law;
  if (l.family != LawFamily::kSlidingMode || l.controls() != 1)
    ThrowInput("law", "a sliding mode law with one control (the stern-plane law of Eq. 186-188)");
  if (sign_sigma != 1 && sign_sigma != -1) ThrowInput("sign_sigma", "+1 or -1");
  steady::Request rq{model, l, Finite(F_d, "F_d"), Finite(M_d, "M_d"), {}, sign_sigma};
  return rq;
}

}  // namespace

void BindSteady(py::module_& m) {
  py::class_<steady::Row>(m, "SteadyState", R"doc(
A steady state of the stern-plane law under a constant disturbance (Eq. 150-184). q = 0.
With eta >= eta_crit depth settles (zdot = 0) at z; below it the switching term saturates,
z and sigma are +-inf and depth drifts at zdot (drifting is True).)doc")
      .def_property_readonly("mode", [](const steady::Row& r) { return steady::ToString(r.mode); })
      .def_readonly("eta", &steady::Row::eta)
      .def_property_readonly("ok", &steady::Row::ok)
      // The solve in words (steady::Row::message); its code is steady::SolveStatus.
      .def_readonly("status", &steady::Row::message)
      .def_readonly("drifting", &steady::Row::drifting)
      .def_readonly("w", &steady::Row::w_ft_s, "ft/s")
      .def_readonly("q", &steady::Row::q_rad_s, "rad/s")
      .def_readonly("theta", &steady::Row::theta_rad, "rad")
      .def_readonly("z", &steady::Row::z_ft, "ft (+-inf when drifting)")
      .def_readonly("zI", &steady::Row::zI_ft_s, "ft s (integral law only)")
      .def_readonly("delta", &steady::Row::delta_rad, "stern plane, rad")
      .def_readonly("zdot", &steady::Row::zdot_ft_s, "ft/s")
      .def_readonly("sigma", &steady::Row::sigma)
      .def_readonly("sign_sigma", &steady::Row::sign_sigma, "saturated branch only")
      .def_readonly("iterations", &steady::Row::iterations)
      .def_readonly("max_equation_residual", &steady::Row::max_equation_residual)
      .def("__repr__", [](const steady::Row& r) {
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "SteadyState(mode='%s', eta=%.6g, %s, w=%.6g ft/s, theta=%.6g deg, z=%.6g ft, "
                      "delta=%.6g rad, zdot=%.6g ft/s, sigma=%.6g)",
                      steady::ToString(r.mode).c_str(), r.eta,
                      r.ok() ? (r.drifting ? "drifting" : "settled") : ("failed: " + r.message).c_str(), r.w_ft_s,
                      r.theta_rad * 180.0 / M_PI, r.z_ft, r.delta_rad, r.zdot_ft_s, r.sigma);
        return std::string(buf);
      });

  m.def(
      "steady_state",
      [](const SuboffModel& model, const Law& law, const py::handle& F_d, const py::handle& M_d,
         const py::handle& eta, const std::string& mode, int sign_sigma) {
        const steady::Request rq = RequestFor(model, law, F_d, M_d, sign_sigma);
        const double e = Finite(eta, "eta");
        if (e < 0) ThrowInput("eta", "a switching gain eta >= 0");
        const steady::Mode md = ModeNamed(mode);
        return Released([&] { return steady::SolveSteadyState(rq, md, e); });
      },
      py::arg("model"), py::arg("law"), py::arg("F_d"), py::arg("M_d"), py::arg("eta"),
      py::arg("mode") = "consistent", py::kw_only(), py::arg("sign_sigma") = -1,
      R"doc(The steady state of a one-control sliding mode law at switching gain eta under the
constant disturbance F_d (ft/s^2), M_d (rad/s^2), in one of three modes:
  'as_printed'  the thesis's formulas (Eq. 174-184; Eq. 177 as printed, without cos(theta)
                on F_d; on the saturated branch the thesis's sign of sigma, sign_sigma)
  'consistent'  the full nonlinear equilibrium of Eq. 169-173 under the law (Ceres)
  'linear'      the linear analysis (Eq. 153-168)
A solver failure is a SteadyState with ok False and its status (never an exception).)doc");

  m.def(
      "eta_crit",
      [](const SuboffModel& model, const Law& law, const py::handle& F_d, const py::handle& M_d,
         const std::string& mode) {
        const steady::Request rq = RequestFor(model, law, F_d, M_d, -1);
        const steady::Mode md = ModeNamed(mode);
        const steady::EtaCrit c = Released([&] { return steady::CriticalGain(rq, md); });
        if (!c.ok()) ThrowSolver("eta_crit (" + mode + "): " + c.message);
        return c.value;
      },
      py::arg("model"), py::arg("law"), py::arg("F_d"), py::arg("M_d"), py::arg("mode") = "consistent",
      R"doc(The critical switching gain (Eq. 163 linear, Eq. 179 nonlinear): the smallest eta at
which the law holds sigma inside its boundary layer against the constant disturbance, so
that depth settles (Tables 13-14 print 0.0661 and 0.0466). Modes as for steady_state;
raises SolverError when the equilibrium is not found.)doc");
}

}  // namespace smc::py_binding
