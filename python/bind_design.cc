// smc_depth.Design, Law and the designs: Utkin's method (pipeline/design/utkin.h), LQR and
// the law builder (pipeline/design/law_builder.h); docs/control_laws.md.
#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <cmath>

#include "pipeline/design/law_builder.h"
#include "pipeline/simulate/simulate.h"
#include "python/bind_support.h"
#include "python/bindings.h"
#include "python/interrupt.h"

namespace smc::py_binding {
namespace {

using design::SurfaceDesign;

// Q or R: an n x n symmetric positive definite matrix, or n positive weights (its diagonal).
Eigen::MatrixXd Weights(const py::handle& value, const std::string& key, long n) {
  Eigen::MatrixXd W;
  const py::array a = py::array::ensure(value);
  if (a && a.ndim() == 1) {
    const Eigen::VectorXd d = Vector(value, key, n);
    if (d.minCoeff() <= 0.0) ThrowInput(key, std::to_string(n) + " positive weights (the diagonal)");
    W = d.asDiagonal();
  } else {
    W = Matrix(value, key, n, n);
  }
  const double scale = W.cwiseAbs().maxCoeff();
  if ((W - W.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    ThrowInput(key, "a symmetric matrix (|W - W^T| <= 1e-12 max|W|)");
  if (Eigen::LLT<Eigen::MatrixXd>(W).info() != Eigen::Success)
    ThrowInput(key, "a positive definite matrix (its Cholesky factorisation failed)");
  return W;
}

struct Plant {
  Eigen::MatrixXd A, B;
};

Plant CheckedPlant(const py::handle& A_in, const py::handle& B_in) {
  Plant p;
  p.A = Matrix(A_in, "A", -1, -1);
  if (p.A.rows() != p.A.cols() || p.A.rows() < 2)
    ThrowInput("A", "a square float64 array of shape (n, n) with n >= 2");
  p.B = Matrix(B_in, "B", p.A.rows(), -1);
  if (p.B.cols() >= p.A.rows())
    ThrowInput("B", "fewer columns (controls) than states: shape (" + std::to_string(p.A.rows()) + ", m), m < " +
                        std::to_string(p.A.rows()));
  return p;
}

SurfaceDesign Checked(SurfaceDesign d) {
  if (!d.ok) ThrowSolver(d.method + ": " + d.message);
  return d;
}

std::string EigenText(const std::vector<design::Complex>& ev) {
  std::string s = "[";
  for (std::size_t i = 0; i < ev.size(); ++i) {
    char buf[64];
    if (ev[i].imag() == 0.0)
      std::snprintf(buf, sizeof buf, "%.4g", ev[i].real());
    else
      std::snprintf(buf, sizeof buf, "%.4g%+.4gj", ev[i].real(), ev[i].imag());
    s += (i ? ", " : "") + std::string(buf);
  }
  return s + "]";
}

// A law from a design: sliding mode when it has a surface, state feedback (LQR) otherwise.
Law LawFrom(const SurfaceDesign& d, const py::handle& eta, const py::handle& phi,
            const py::handle& planes, const py::handle& delta_max) {
  Law out;
  ControlLaw& law = out.law;
  law.planes = PlanesFrom(planes, "planes");
  const long m = d.K.rows();
  if (static_cast<long>(law.planes.size()) != m)
    ThrowInput("planes", std::to_string(m) + " plane name(s), one per control of the design");
  law.K = d.K;
  law.delta_max_rad = Finite(delta_max, "delta_max");
  if (d.S.size() > 0) {
    law.family = LawFamily::kSlidingMode;
    law.S = d.S;
    law.Ks = d.Ks;
    law.eta = Vector(eta, "eta", m);
    law.phi = Vector(phi, "phi", m);
  } else {
    law.family = LawFamily::kStateFeedback;
    law.S = Eigen::MatrixXd::Zero(law.K.cols(), m);
    law.Ks = Eigen::MatrixXd::Zero(m, m);
    law.eta = Eigen::VectorXd::Zero(m);
    law.phi = Eigen::VectorXd::Ones(m);
  }
  CheckLaw(law);
  out.design = std::make_shared<const SurfaceDesign>(d);
  return out;
}

std::vector<design::Complex> Poles(const py::handle& value, long count) {
  std::vector<design::Complex> poles;
  for (const py::handle& p : py::iter(value)) {
    const Py_complex z = PyComplex_AsCComplex(p.ptr());
    if (PyErr_Occurred()) {
      PyErr_Clear();
      ThrowInput("poles", "numbers (complex ones in conjugate pairs)");
    }
    const design::Complex c(z.real, z.imag);
    if (!std::isfinite(c.real()) || !std::isfinite(c.imag())) ThrowInput("poles", "finite poles");
    poles.push_back(c);
  }
  if (static_cast<long>(poles.size()) != count)
    ThrowInput("poles", std::to_string(count) + " poles (n - m), got " + std::to_string(poles.size()));
  return poles;
}

void BindDesignClass(py::module_& m) {
  py::class_<SurfaceDesign, std::shared_ptr<SurfaceDesign>>(m, "Design", R"doc(
A sliding-surface design (Utkin's method, Eq. 130-146) or an LQR state feedback.
  S            n x m, the columns are the surfaces sigma = S^T x (Eq. 129); empty for LQR
  K            m x n, the equivalent control u_eq = K x, K = -(S^T B)^-1 S^T A (Eq. 129)
  Ks           m x m, the switching gain matrix -(S^T B)^-1 (Eq. 149); empty for LQR
  eigenvalues  the n - m sliding-surface eigenvalues (for LQR: those of A + B K)
Design.law(eta, phi, planes) makes the law of Eq. 129/149: u = K x + Ks diag(eta) sat(sigma/phi).)doc")
      .def_property_readonly("S", [](const SurfaceDesign& d) { return ToArray(d.S); })
      .def_property_readonly("K", [](const SurfaceDesign& d) { return ToArray(d.K); })
      .def_property_readonly("Ks", [](const SurfaceDesign& d) { return ToArray(d.Ks); })
      .def_property_readonly("eigenvalues", [](const SurfaceDesign& d) { return ToArray(d.eigenvalues); })
      .def_readonly("method", &SurfaceDesign::method)
      .def_readonly("message", &SurfaceDesign::message)
      .def_readonly("used_qr_transform", &SurfaceDesign::used_qr_transform)
      .def_readonly("invariance_residual", &SurfaceDesign::invariance_residual,
                    "max |S^T (A + B K)| (0 up to rounding: the surface is invariant).")
      .def_readonly("riccati_relative_residual", &SurfaceDesign::riccati_relative_residual)
      .def("law", &LawFrom, py::arg("eta") = 1.0, py::arg("phi") = 1.0, py::arg("planes") = py::make_tuple("stern"),
           py::arg("delta_max") = 0.4,
           "The law of this design: sliding mode u = K e + Ks diag(eta) satsign(sigma / phi) "
           "(Eq. 129, 147-149), clipped to +-delta_max (Eq. 188); for LQR, u = K e.")
      .def("__repr__", [](const SurfaceDesign& d) {
        std::string s = "Design(method='" + d.method + "'";
        if (d.S.size() > 0) s += ", S^T=" + Brief(d.S.transpose());
        s += ", K=" + Brief(d.K);
        if (d.Ks.size() > 0) s += ", Ks=" + Brief(d.Ks);
        return s + ", eigenvalues=" + EigenText(d.eigenvalues) + ")";
      });
}

void BindLawClass(py::module_& m) {
  py::class_<Law>(m, "Law", R"doc(
A control law (pipeline/control/control_law.h, docs/control_laws.md).
Sliding mode (Eq. 129, 147-149): sigma = S^T e, u = K e + Ks diag(eta) satsign(sigma / phi);
state feedback: u = K e. Each control drives one plane ('bow' or 'stern'), clipped to
+-delta_max (Eq. 188). e = [w, q, theta, z - z_cmd] (and zI with 5 states, Eq. 194).)doc")
      .def(py::init([](const py::handle& K, const py::object& S, const py::object& Ks, const py::handle& eta,
                       const py::handle& phi, const py::handle& planes, const py::handle& delta_max) {
             Law out;
             ControlLaw& law = out.law;
             law.K = Matrix(K, "K", -1, -1);
             const long m = law.K.rows(), n = law.K.cols();
             law.planes = PlanesFrom(planes, "planes");
             law.delta_max_rad = Finite(delta_max, "delta_max");
             if (S.is_none()) {
               if (!Ks.is_none()) ThrowInput("Ks", "None for a state feedback law (no S given)");
               law.family = LawFamily::kStateFeedback;
               law.S = Eigen::MatrixXd::Zero(n, m);
               law.Ks = Eigen::MatrixXd::Zero(m, m);
               law.eta = Eigen::VectorXd::Zero(m);
               law.phi = Eigen::VectorXd::Ones(m);
             } else {
               law.family = LawFamily::kSlidingMode;
               law.S = Matrix(S, "S", n, m);
               if (Ks.is_none()) ThrowInput("Ks", "the m x m switching gain matrix of a sliding mode law");
               law.Ks = Matrix(Ks, "Ks", m, m);
               law.eta = Vector(eta, "eta", m);
               law.phi = Vector(phi, "phi", m);
             }
             CheckLaw(law);
             return out;
           }),
           py::arg("K"), py::kw_only(), py::arg("S") = py::none(), py::arg("Ks") = py::none(),
           py::arg("eta") = 1.0, py::arg("phi") = 1.0, py::arg("planes") = py::make_tuple("stern"),
           py::arg("delta_max") = 0.4)
      .def_property_readonly("S", [](const Law& l) { return ToArray(l.law.S); })
      .def_property_readonly("K", [](const Law& l) { return ToArray(l.law.K); })
      .def_property_readonly("Ks", [](const Law& l) { return ToArray(l.law.Ks); })
      .def_property_readonly("eta", [](const Law& l) { return ToArray(l.law.eta); })
      .def_property_readonly("phi", [](const Law& l) { return ToArray(l.law.phi); })
      .def_property_readonly("planes", [](const Law& l) { return PlaneNames(l.law.planes); })
      .def_property_readonly("delta_max", [](const Law& l) { return l.law.delta_max_rad; })
      .def_property_readonly("family", [](const Law& l) {
        return l.law.family == LawFamily::kSlidingMode ? "sliding_mode" : "state_feedback";
      })
      .def_property_readonly("states", [](const Law& l) { return l.law.states(); })
      .def_property_readonly("controls", [](const Law& l) { return l.law.controls(); })
      .def_property_readonly("design", [](const Law& l) { return l.design; },
                             "The Design it was made from (None for a law given by its matrices).")
      .def(
          "with_eta",
          [](const Law& l, const py::handle& eta) {
            Law copy = l;
            copy.law.eta = Vector(eta, "eta", l.law.controls());
            return copy;
          },
          py::arg("eta"), "A copy with other switching gains eta (one per control).")
      .def("__repr__", [](const Law& l) {
        const ControlLaw& law = l.law;
        std::string planes;
        for (int p : law.planes) planes += std::string(planes.empty() ? "" : ", ") + (p == kBow ? "bow" : "stern");
        std::string s = "Law(" + std::string(law.family == LawFamily::kSlidingMode ? "sliding_mode" : "state_feedback") +
                        ", planes=[" + planes + "]";
        if (law.family == LawFamily::kSlidingMode)
          s += ", S^T=" + Brief(law.S.transpose()) + ", K=" + Brief(law.K) + ", Ks=" + Brief(law.Ks) +
               ", eta=" + BriefVector(law.eta) + ", phi=" + BriefVector(law.phi);
        else
          s += ", K=" + Brief(law.K);
        return s + ", delta_max=" + py::repr(py::float_(law.delta_max_rad)).cast<std::string>() + ")";
      });
}

}  // namespace

std::vector<int> PlanesFrom(const py::handle& names, const std::string& key) {
  if (py::isinstance<py::str>(names)) ThrowInput(key, "a sequence of plane names, e.g. ['stern']");
  std::vector<int> planes;
  try {
    for (const py::handle& n : py::iter(names)) {
      const std::string name = py::isinstance<py::str>(n) ? n.cast<std::string>() : "";
      if (name == "bow") planes.push_back(kBow);
      else if (name == "stern") planes.push_back(kStern);
      else ThrowInput(key, "plane names 'bow' or 'stern', got " + std::string(py::repr(n)));
    }
  } catch (const py::error_already_set&) {
    ThrowInput(key, "a sequence of plane names, e.g. ['stern']");
  }
  if (planes.empty() || planes.size() > 2) ThrowInput(key, "one or two plane names");
  return planes;
}

py::tuple PlaneNames(const std::vector<int>& planes) {
  py::tuple t(planes.size());
  for (std::size_t i = 0; i < planes.size(); ++i) t[i] = planes[i] == kBow ? "bow" : "stern";
  return t;
}

void CheckLaw(const ControlLaw& law) {
  sim::Problem p;
  p.law = law;
  p.disturbance = std::make_shared<sim::ConstantDisturbance>(0.0, 0.0);
  if (const std::string why = sim::ValidateProblem(p); !why.empty()) ThrowInput("law", why);
}

namespace {

// design_utkin, lqr and gains_from_surface: the designs of a plant given as A and B.
void BindPlantDesigns(py::module_& m) {
  m.def(
      "design_utkin",
      [](const py::handle& A_in, const py::handle& B_in, const py::object& Q_in, const py::object& poles_in,
         bool force_qr) {
        const Plant p = CheckedPlant(A_in, B_in);
        design::UtkinOptions options;
        options.force_qr = force_qr;
        if (Q_in.is_none() == poles_in.is_none())
          ThrowInput("Q", "either Q (the LQR surface, Eq. 139-146) or poles (placement, Eq. 137-138)");
        if (!poles_in.is_none()) {
          const auto poles = Poles(poles_in, p.A.rows() - p.B.cols());
          return Checked(Released([&] { return design::DesignUtkinPlacement(p.A, p.B, poles, options); }));
        }
        const Eigen::MatrixXd Q = Weights(Q_in, "Q", p.A.rows());
        return Checked(Released([&] { return design::DesignUtkinLqr(p.A, p.B, Q, options); }));
      },
      py::arg("A"), py::arg("B"), py::arg("Q") = py::none(), py::kw_only(), py::arg("poles") = py::none(),
      py::arg("force_qr") = false,
      R"doc(Utkin's sliding-surface design (Eq. 130-146) for x' = A x + B u.
A is n x n, B n x m (m < n). With Q (n x n symmetric positive definite, or its n diagonal
weights) the surface minimises the LQR cost of the reduced system (Eq. 139-146, the Riccati
equation by SLICOT SB02MD); with poles (n - m, complex ones in conjugate pairs) it places the
sliding-surface eigenvalues (Eq. 137-138, SB01BD). When B is not [B1; 0] (stern planes
alone) the design runs after the QR transform B = T R (as the thesis's SMLQR.M). Returns a
Design with S (normalised so that its top m x m block is I), K and Ks (Eq. 129, 149) and the
eigenvalues; raises SolverError when the Riccati equation or the placement fails.)doc");

  m.def(
      "lqr",
      [](const py::handle& A_in, const py::handle& B_in, const py::handle& Q_in, const py::handle& R_in) {
        const Plant p = CheckedPlant(A_in, B_in);
        const Eigen::MatrixXd Q = Weights(Q_in, "Q", p.A.rows());
        const Eigen::MatrixXd R = Weights(R_in, "R", p.B.cols());
        return Checked(Released([&] { return design::DesignLqr(p.A, p.B, Q, R); }));
      },
      py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"),
      R"doc(LQR state feedback u = K x, K = -R^-1 B^T X with X the stabilising solution of
A^T X + X A - X B R^-1 B^T X + Q = 0 (SLICOT SB02MD; the full-state baseline of Chapter IV,
rebuilt, docs/rebuilt.md). Q: n x n (or n weights), R: m x m (or m weights), symmetric
positive definite. Returns a Design with K and the eigenvalues of A + B K (S, Ks empty).)doc");

  m.def(
      "gains_from_surface",
      [](const py::handle& A_in, const py::handle& B_in, const py::handle& S_in) {
        const Plant p = CheckedPlant(A_in, B_in);
        const Eigen::MatrixXd S = Matrix(S_in, "S", p.A.rows(), p.B.cols());
        return Checked(design::GainsFromSurface(p.A, p.B, S));
      },
      py::arg("A"), py::arg("B"), py::arg("S"),
      "K = -(S^T B)^-1 S^T A, Ks = -(S^T B)^-1 (Eq. 129, 149) and the sliding-surface "
      "eigenvalues of a given surface S (n x m; a printed law).");
}

// build_law: the scenarios' law builder on a model.
void BindBuildLaw(py::module_& m) {
  m.def(
      "build_law",
      [](const SuboffModel& model, const py::handle& planes, const std::string& source, const py::object& Q,
         const py::object& R, const py::object& S_T, const py::object& K, bool integral, const py::handle& eta,
         const py::handle& phi, const py::object& delta_max) {
        design::LawRequest rq;
        rq.planes = PlanesFrom(planes, "planes");
        rq.integral = integral;
        const long n = integral ? 5 : 4, m = static_cast<long>(rq.planes.size());
        if (m == 2 && rq.planes[0] == rq.planes[1]) ThrowInput("planes", "two different planes");
        auto diagonal = [](const py::object& w, const char* key, long size) {
          const Eigen::VectorXd v = Vector(w, key, size);
          if (v.minCoeff() <= 0.0) ThrowInput(key, std::to_string(size) + " positive weights");
          return std::vector<double>(v.data(), v.data() + v.size());
        };
        if (source == "utkin_lqr" || source == "lqr") {
          rq.spec.source = source == "lqr" ? design::LawSource::kLqr : design::LawSource::kUtkinLqr;
          rq.spec.Q_diag = diagonal(Q, "Q", n);
          if (source == "lqr") rq.spec.R_diag = diagonal(R, "R", m);
          rq.family = source == "lqr" ? LawFamily::kStateFeedback : LawFamily::kSlidingMode;
        } else if (source == "printed") {
          rq.spec.source = design::LawSource::kPrinted;
          rq.spec.S_T = Matrix(S_T, "S_T", m, n);
          if (!K.is_none()) rq.spec.K = Matrix(K, "K", m, n);
        } else {
          ThrowInput("source", "one of 'utkin_lqr', 'lqr', 'printed', got '" + source + "'");
        }
        if (rq.family == LawFamily::kSlidingMode) {
          const Eigen::VectorXd e = Vector(eta, "eta", m), f = Vector(phi, "phi", m);
          rq.eta.assign(e.data(), e.data() + m);
          rq.phi.assign(f.data(), f.data() + m);
        }
        rq.delta_max_rad = delta_max.is_none() ? model.delta_max_rad : Finite(delta_max, "delta_max");
        const design::BuiltLaw built = Released([&] { return design::BuildLaw(model, rq); });
        if (!built.ok) ThrowSolver(ToString(rq.spec.source) + ": " + built.message);
        CheckLaw(built.law);
        return Law{built.law, std::make_shared<const SurfaceDesign>(built.design)};
      },
      py::arg("model"), py::arg("planes") = py::make_tuple("stern"), py::kw_only(),
      py::arg("source") = "utkin_lqr", py::arg("Q") = py::none(), py::arg("R") = py::none(),
      py::arg("S_T") = py::none(), py::arg("K") = py::none(), py::arg("integral") = false, py::arg("eta") = 1.0,
      py::arg("phi") = 1.0, py::arg("delta_max") = py::none(),
      R"doc(The law builder of the scenarios (pipeline/design/law_builder.h) on a model's A and the
B columns of `planes` (augmented with zI' = z when integral, Eq. 194, 200):
  source='utkin_lqr'  Utkin's method with Q's diagonal (Eq. 139-146; Eq. 186-187 use
                      Q = diag(100, 100, 100, 1))
  source='lqr'        LQR state feedback with Q's and R's diagonals (rebuilt, Chapter IV)
  source='printed'    a printed surface S_T (m x n) and, optionally, its printed K; Ks from S
eta, phi: per control (Eq. 147-149); delta_max: the model's by default (Eq. 188).)doc");
}

}  // namespace

void BindDesign(py::module_& m) {
  BindDesignClass(m);
  BindLawClass(m);
  BindPlantDesigns(m);
  BindBuildLaw(m);
}

}  // namespace smc::py_binding
