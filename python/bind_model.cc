// smc_depth.Model and load_model: the SUBOFF model (models/suboff_model.h, docs/model.md).
#include <pybind11/stl.h>

#include "models/model_loader.h"
#include "python/bind_support.h"
#include "python/bindings.h"

namespace smc::py_binding {

void BindModel(py::module_& m) {
  py::class_<SuboffModel>(m, "Model", R"doc(
The vertical-plane model of the chapter at one speed (docs/model.md): the linear matrices A
(4 x 4, states [w, q, theta, z], Eq. 185) and B (4 x 2, planes [bow, stern], Eq. 185, 215),
the speed u, the plane limit (Eq. 188), the second-order terms of Eq. 169-170, the map from
loads to disturbance accelerations and the trim lever. Arrays are float64 copies; change a
coefficient with Model.replace(A=..., B=...).)doc")
      .def_readonly("name", &SuboffModel::name)
      .def_readonly("source_file", &SuboffModel::source_file)
      .def_property_readonly("u", [](const SuboffModel& s) { return s.speed_ft_s; },
                             "Forward speed u, ft/s (A[3][2] = -u, Eq. 185).")
      .def_property_readonly("A", [](const SuboffModel& s) { return ToArray(Eigen::MatrixXd(s.A)); },
                             "4 x 4 state matrix, rows [w', q', theta', z'] (Eq. 185).")
      .def_property_readonly("B", [](const SuboffModel& s) { return ToArray(Eigen::MatrixXd(s.B)); },
                             "4 x 2 control matrix, columns [bow, stern] (Eq. 185, 215).")
      .def_property_readonly("delta_max", [](const SuboffModel& s) { return s.delta_max_rad; },
                             "Plane limit |delta| <= delta_max, rad (Eq. 188).")
      .def_property_readonly(
          "second_order",
          [](const SuboffModel& s) {
            py::dict d;
            d["g1_ft_per_rad2"] = s.second_order.g1_ft_per_rad2;
            d["c1_per_rad"] = s.second_order.c1_per_rad;
            d["g2_per_rad"] = s.second_order.g2_per_rad;
            d["c2_per_ft"] = s.second_order.c2_per_ft;
            d["source"] = s.second_order.source;
            return d;
          },
          "The second-order terms of Eq. 169-170 (w' += g1 q|q| + c1 q w, q' += g2 q|q| + c2 q w).")
      .def_property_readonly(
          "disturbance_inertia",
          [](const SuboffModel& s) { return ToArray(Eigen::MatrixXd(s.disturbance_inertia)); },
          "2 x 2: [force lb; moment lb ft] = disturbance_inertia @ [F_d ft/s^2; M_d rad/s^2].")
      .def_property_readonly("trim_shift_lever_ft", [](const SuboffModel& s) { return s.trim_shift_lever_ft; },
                             "Lever of the trim ballast shift, ft (rebuilt, docs/rebuilt.md).")
      .def(
          "disturbance_from_loads",
          [](const SuboffModel& s, const py::handle& force_lb, const py::handle& moment_lb_ft) {
            const Eigen::Vector2d d =
                s.DisturbanceFromLoads(Finite(force_lb, "force_lb"), Finite(moment_lb_ft, "moment_lb_ft"));
            return py::make_tuple(d[0], d[1]);
          },
          py::arg("force_lb"), py::arg("moment_lb_ft"),
          "(F_d ft/s^2, M_d rad/s^2) of a force (lb, down positive) and a moment (lb ft, bow up).")
      .def(
          "replace",
          [](const SuboffModel& s, const py::object& A, const py::object& B, const py::object& u) {
            SuboffModel copy = s;
            if (!A.is_none()) copy.A = Matrix(A, "A", 4, 4);
            if (!B.is_none()) copy.B = Matrix(B, "B", 4, 2);
            if (!u.is_none()) {
              copy.speed_ft_s = Finite(u, "u");
              if (!(copy.speed_ft_s > 0)) ThrowInput("u", "a positive speed in ft/s");
            }
            return copy;
          },
          py::kw_only(), py::arg("A") = py::none(), py::arg("B") = py::none(), py::arg("u") = py::none(),
          "A copy with other linear coefficients (A 4 x 4, B 4 x 2) or speed u (ft/s).")
      .def("__repr__", [](const SuboffModel& s) {
        return "Model('" + s.name + "', u=" + py::repr(py::float_(s.speed_ft_s)).cast<std::string>() +
               " ft/s, delta_max=" + py::repr(py::float_(s.delta_max_rad)).cast<std::string>() +
               " rad, A=" + Brief(s.A) + ", B=" + Brief(s.B) + ")";
      });

  m.def(
      "load_model",
      [](const std::string& path) { return LoadModel(path); }, py::arg("path"),
      R"doc(Loads a model file (models/*.yaml) with the rules of the command line: an unknown,
duplicate or missing key, a wrong size or a non-finite number raises InputError naming the
file, the key and the line.)doc");
}

}  // namespace smc::py_binding
