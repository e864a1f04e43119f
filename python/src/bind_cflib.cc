// cflib's classes for Python, as cflib 0.1.32 names them (controllers/
// crazyflie/cflib.h): Commander, HighLevelCommander, Poly4D,
// TrajectoryMemory, and the Crazyflie handle of one drone.
#include <algorithm>
#include <optional>
#include <vector>

#include "python/src/bindings.h"

namespace py = pybind11;
namespace cf = pg::cf;

namespace pg::python {

void BindCflib(py::module_& m) {
  using C = cf::cflib::Commander;
  py::class_<C>(m, "Commander",
                "cflib 0.1.32 Commander: names, arguments, units and signs")
      .def("set_client_xmode", &C::set_client_xmode, py::arg("enabled"))
      .def("send_setpoint", &C::send_setpoint, py::arg("roll"),
           py::arg("pitch"), py::arg("yawrate"), py::arg("thrust"))
      .def("send_notify_setpoint_stop", &C::send_notify_setpoint_stop,
           py::arg("remain_valid_milliseconds") = 0)
      .def("send_stop_setpoint", &C::send_stop_setpoint)
      .def("send_velocity_world_setpoint", &C::send_velocity_world_setpoint,
           py::arg("vx"), py::arg("vy"), py::arg("vz"), py::arg("yawrate"))
      .def("send_zdistance_setpoint", &C::send_zdistance_setpoint,
           py::arg("roll"), py::arg("pitch"), py::arg("yawrate"),
           py::arg("zdistance"))
      .def("send_hover_setpoint", &C::send_hover_setpoint, py::arg("vx"),
           py::arg("vy"), py::arg("yawrate"), py::arg("zdistance"))
      .def("send_full_state_setpoint", &C::send_full_state_setpoint,
           py::arg("pos"), py::arg("vel"), py::arg("acc"),
           py::arg("orientation"), py::arg("rollrate"), py::arg("pitchrate"),
           py::arg("yawrate"))
      .def("send_position_setpoint", &C::send_position_setpoint, py::arg("x"),
           py::arg("y"), py::arg("z"), py::arg("yaw"));
  using H = cf::cflib::HighLevelCommander;
  py::class_<H>(m, "HighLevelCommander",
                "cflib 0.1.32 HighLevelCommander (yaw in radians)")
      .def_readonly_static("ALL_GROUPS", &H::ALL_GROUPS)
      .def("set_group_mask", &H::set_group_mask,
           py::arg("group_mask") = H::ALL_GROUPS)
      .def("takeoff", &H::takeoff, py::arg("absolute_height_m"),
           py::arg("duration_s"), py::arg("group_mask") = H::ALL_GROUPS,
           py::arg("yaw") = 0.0)
      .def("land", &H::land, py::arg("absolute_height_m"),
           py::arg("duration_s"), py::arg("group_mask") = H::ALL_GROUPS,
           py::arg("yaw") = 0.0)
      .def("stop", &H::stop, py::arg("group_mask") = H::ALL_GROUPS)
      .def("go_to", &H::go_to, py::arg("x"), py::arg("y"), py::arg("z"),
           py::arg("yaw"), py::arg("duration_s"), py::arg("relative") = false,
           py::arg("linear") = false, py::arg("group_mask") = H::ALL_GROUPS)
      .def_readonly_static("TRAJECTORY_TYPE_POLY4D", &H::TRAJECTORY_TYPE_POLY4D)
      .def("start_trajectory", &H::start_trajectory, py::arg("trajectory_id"),
           py::arg("time_scale") = 1.0, py::arg("relative_position") = false,
           py::arg("relative_yaw") = false, py::arg("reversed") = false,
           py::arg("group_mask") = H::ALL_GROUPS)
      .def("define_trajectory", &H::define_trajectory, py::arg("trajectory_id"),
           py::arg("offset"), py::arg("n_pieces"),
           py::arg("type") = H::TRAJECTORY_TYPE_POLY4D);
  using P = cf::cflib::Poly4D;
  py::class_<P> poly4d(m, "Poly4D",
                       "cflib.crazyflie.mem.Poly4D (x, y, z [m], yaw [rad])");
  py::class_<P::Poly>(poly4d, "Poly")
      .def(py::init([](std::vector<double> values) {
             if (values.size() != 8)
               throw py::value_error("Poly: 8 coefficients");
             P::Poly p;
             std::copy(values.begin(), values.end(), p.values.begin());
             return p;
           }),
           py::arg("values") = std::vector<double>(8, 0.0))
      .def_property_readonly("values", [](const P::Poly& p) {
        return std::vector<double>(p.values.begin(), p.values.end());
      });
  poly4d
      .def(py::init([](double duration, std::optional<P::Poly> x,
                       std::optional<P::Poly> y, std::optional<P::Poly> z,
                       std::optional<P::Poly> yaw) {
             P p;
             p.duration = duration;
             p.x = x.value_or(P::Poly{});
             p.y = y.value_or(P::Poly{});
             p.z = z.value_or(P::Poly{});
             p.yaw = yaw.value_or(P::Poly{});
             return p;
           }),
           py::arg("duration"), py::arg("x") = py::none(),
           py::arg("y") = py::none(), py::arg("z") = py::none(),
           py::arg("yaw") = py::none())
      .def_readwrite("duration", &P::duration)
      .def_readwrite("x", &P::x)
      .def_readwrite("y", &P::y)
      .def_readwrite("z", &P::z)
      .def_readwrite("yaw", &P::yaw);
  py::bind_vector<std::vector<P>>(m, "Poly4DList");
  using T = cf::cflib::TrajectoryMemory;
  py::class_<T>(m, "TrajectoryMemory",
                "cflib TrajectoryMemory (cf.mem.get_mems(TYPE_TRAJ)[0])")
      .def_property(
          "trajectory", [](T& t) -> std::vector<P>& { return t.trajectory; },
          [](T& t, const py::iterable& pieces) {
            std::vector<P> v;
            for (py::handle h : pieces) v.push_back(h.cast<P>());
            t.trajectory = std::move(v);
          },
          py::return_value_policy::reference_internal)
      .def("write_data_sync", &T::write_data_sync, py::arg("start_addr") = 0);
  py::class_<CrazyflieRef>(m, "Crazyflie",
                           "one drone: cflib's commanders and its firmware")
      .def_property_readonly(
          "commander", [](CrazyflieRef& r) -> C& { return r.cf->commander; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "high_level_commander",
          [](CrazyflieRef& r) -> H& { return r.cf->high_level_commander; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "trajectory_memory",
          [](CrazyflieRef& r) -> cf::cflib::TrajectoryMemory& {
            return r.cf->trajectory_memory;
          },
          py::return_value_policy::reference_internal)
      .def_property_readonly("estimate",
                             [](CrazyflieRef& r) {
                               const cf::State& s = r.fw->estimate();
                               // the firmware's estimate; pitch in its legacy
                               // sign (nose up)
                               return py::dict(
                                   py::arg("position") = s.position,
                                   py::arg("velocity") = s.velocity,
                                   py::arg("roll_deg") = s.roll_deg,
                                   py::arg("pitch_deg") = s.pitch_deg,
                                   py::arg("yaw_deg") = s.yaw_deg);
                             })
      .def_property_readonly(
          "setpoint_position",
          [](CrazyflieRef& r) { return r.fw->setpoint().position; })
      .def_property_readonly("motor_pwm",
                             [](CrazyflieRef& r) { return r.fw->motor_pwm(); })
      .def_property_readonly("priority", [](CrazyflieRef& r) {
        return r.fw->commander().firmware_commander().priority();
      });
}

}  // namespace pg::python
