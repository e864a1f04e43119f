// The Python module playground._core (pybind11): Crazyflie swarms and any
// MJCF model stepped in C++ with the GIL released, mjData as numpy views
// (no copy; a view keeps its simulation alive), and cflib's Commander and
// HighLevelCommander (controllers/crazyflie/cflib.h) on every drone.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl_bind.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "controllers/crazyflie/cflib.h"
#include "python/src/handles.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

PYBIND11_MAKE_OPAQUE(std::vector<pg::cf::cflib::Poly4D>)

namespace py = pybind11;
using pg::python::Drone;
using pg::python::ModelHandle;
using pg::python::Stepper;
using pg::python::SwarmHandle;
namespace cf = pg::cf;

namespace {

// steps between checks for Ctrl-C (the GIL is taken back for the check)
constexpr long kSignalCheckEvery = 20000;

// A numpy view on `n` x `cols` doubles of mjData; `owner` (the Python
// handle) stays alive as long as the view.
py::array View(const py::object& owner, double* ptr, long n, long cols = 0) {
  if (cols == 0) return py::array_t<double>({n}, ptr, owner);
  return py::array_t<double>({n, cols}, ptr, owner);
}

// cflib's Crazyflie on one drone, keeping its simulation alive.
struct CrazyflieRef {
  py::object owner;
  cf::cflib::Crazyflie* cf;
  cf::CrazyflieFirmware* fw;
};

CrazyflieRef Ref(const py::object& self, int i) {
  Drone& d = self.cast<Stepper&>().drone(i);
  return {self, d.cflib.get(), d.firmware.get()};
}

void Step(Stepper& s, long n) {
  if (n < 0) throw py::value_error("step: n must be >= 0");
  while (n > 0) {
    const long chunk = std::min(n, kSignalCheckEvery);
    {
      py::gil_scoped_release release;
      s.Step(chunk);
    }
    n -= chunk;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
}

long StepsFor(Stepper& s, double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds))
    throw py::value_error("run_for: seconds must be finite and >= 0");
  return std::lround(seconds / s.sim().timestep());
}

int SensorAdr(const mjModel* m, const std::string& name, int& dim) {
  const int id = pg::RequireId(m, mjOBJ_SENSOR, name, "sensor");
  dim = m->sensor_dim[id];
  return m->sensor_adr[id];
}

template <class Cls>
void BindStepper(Cls& c) {
  c.def("step", &Step, py::arg("n") = 1,
        "n physics steps (GIL released; Ctrl-C checked every 20000)")
      .def(
          "run_for",
          [](Stepper& s, double seconds) { Step(s, StepsFor(s, seconds)); },
          py::arg("seconds"),
          "steps for `seconds` of simulated time (a cflib script's "
          "time.sleep)")
      .def_property_readonly("time",
                             [](Stepper& s) { return s.sim().step_time(); })
      .def_property_readonly("timestep",
                             [](Stepper& s) { return s.sim().timestep(); })
      .def_property_readonly("n_drones", &Stepper::drones)
      .def("crazyflie", &Ref, py::arg("i") = 0,
           "cflib's Crazyflie (commander, high_level_commander) of drone i")
      .def_property_readonly("qpos",
                             [](py::object self) {
                               auto& s = self.cast<Stepper&>();
                               return View(self, s.sim().data()->qpos,
                                           s.sim().model()->nq);
                             })
      .def_property_readonly("qvel",
                             [](py::object self) {
                               auto& s = self.cast<Stepper&>();
                               return View(self, s.sim().data()->qvel,
                                           s.sim().model()->nv);
                             })
      .def_property_readonly("ctrl",
                             [](py::object self) {
                               auto& s = self.cast<Stepper&>();
                               return View(self, s.sim().data()->ctrl,
                                           s.sim().model()->nu);
                             })
      .def_property_readonly("sensordata",
                             [](py::object self) {
                               auto& s = self.cast<Stepper&>();
                               return View(self, s.sim().data()->sensordata,
                                           s.sim().model()->nsensordata);
                             })
      .def_property_readonly("xpos",
                             [](py::object self) {
                               auto& s = self.cast<Stepper&>();
                               return View(self, s.sim().data()->xpos,
                                           s.sim().model()->nbody, 3);
                             })
      .def_property_readonly("xquat",
                             [](py::object self) {
                               auto& s = self.cast<Stepper&>();
                               return View(self, s.sim().data()->xquat,
                                           s.sim().model()->nbody, 4);
                             })
      .def(
          "sensor",
          [](py::object self, const std::string& name) {
            auto& s = self.cast<Stepper&>();
            int dim = 0;
            const int adr = SensorAdr(s.sim().model(), name, dim);
            return View(self, s.sim().data()->sensordata + adr, dim);
          },
          py::arg("name"), "view on one sensor's values")
      .def(
          "body_id",
          [](Stepper& s, const std::string& name) {
            return pg::RequireId(s.sim().model(), mjOBJ_BODY, name, "body");
          },
          py::arg("name"));
}

cf::SwarmSpec MakeSpec(std::optional<int> n,
                       std::optional<std::vector<std::vector<double>>> drones,
                       double spacing, const std::string& plant,
                       double timestep, std::uint64_t seed, bool visuals,
                       const std::string& controller, bool downwash) {
  std::vector<cf::DroneSpec> ds;
  if (drones) {
    for (const auto& d : *drones) {
      if (d.size() != 3 && d.size() != 4)
        throw py::value_error("drones: each is (x, y, z) or (x, y, z, yaw)");
      cf::DroneSpec s;
      s.pos = {d[0], d[1], d[2]};
      if (d.size() == 4) s.yaw_deg = d[3];
      ds.push_back(s);
    }
  } else {
    const int count = n.value_or(1);
    if (count < 1) throw py::value_error("n must be >= 1");
    for (int i = 0; i < count; ++i)
      ds.push_back({{spacing * i, 0.0, cf::kRestHeight}});
  }
  if (plant != "lean" && plant != "full")
    throw py::value_error("plant must be 'lean' or 'full', got '" + plant +
                          "'");
  const int count = static_cast<int>(ds.size());
  for (int i = 0; i < count; ++i) ds[i].led_rgba = cf::WheelColour(i, count);
  cf::SwarmSpec spec = cf::LeanFirmwareSwarm("python_swarm", std::move(ds),
                                             cf::kMass, timestep, visuals);
  if (plant == "full") spec.plant = cf::PlantKind::kFull;
  spec.firmware.controller = controller;
  spec.seed = seed;
  spec.aero.downwash = downwash;
  return spec;
}

std::unique_ptr<SwarmHandle> MakeSwarm(
    std::optional<int> n,
    std::optional<std::vector<std::vector<double>>> drones, double spacing,
    const std::string& plant, double timestep, std::uint64_t seed, bool visuals,
    const std::string& controller, bool downwash) {
  return std::make_unique<SwarmHandle>(MakeSpec(n, std::move(drones), spacing,
                                                plant, timestep, seed, visuals,
                                                controller, downwash));
}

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

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "MuJoCo playground: Crazyflie swarms and MJCF models";
  py::register_exception<pg::DivergenceError>(m, "DivergenceError",
                                              PyExc_RuntimeError);
  BindCflib(m);

  py::class_<Stepper>(m, "_Stepper");
  py::class_<SwarmHandle, Stepper> swarm(
      m, "Swarm",
      "Crazyflie 2.1 swarm from the swarm builder, firmware on every drone");
  swarm
      .def(py::init(&MakeSwarm), py::arg("n") = py::none(),
           py::arg("drones") = py::none(), py::arg("spacing") = 0.5,
           py::arg("plant") = "lean", py::arg("timestep") = 0.001,
           py::arg("seed") = 1, py::arg("visuals") = false,
           py::arg("controller") = "pid", py::arg("downwash") = false)
      .def("positions",
           [](SwarmHandle& h) {
             py::array_t<double> out({h.swarm().n(), 3});
             auto v = out.mutable_unchecked<2>();
             for (int i = 0; i < h.swarm().n(); ++i) {
               const auto p = h.swarm().Position(i);
               for (int k = 0; k < 3; ++k) v(i, k) = p[k];
             }
             return out;
           })
      .def("velocities", [](SwarmHandle& h) {
        py::array_t<double> out({h.swarm().n(), 3});
        auto v = out.mutable_unchecked<2>();
        for (int i = 0; i < h.swarm().n(); ++i) {
          const auto p = h.swarm().Velocity(i);
          for (int k = 0; k < 3; ++k) v(i, k) = p[k];
        }
        return out;
      });
  BindStepper(swarm);

  py::class_<ModelHandle, Stepper> model(
      m, "Model", "any MJCF model; firmware on its Crazyflies cf<i>");
  model
      .def_static(
          "from_file",
          [](const std::string& path) {
            return std::make_unique<ModelHandle>(pg::LoadModelFile(path));
          },
          py::arg("path"))
      .def_static(
          "from_xml",
          [](const std::string& xml, const std::string& name) {
            return std::make_unique<ModelHandle>(
                pg::LoadModelString(xml, name));
          },
          py::arg("xml"), py::arg("name") = "model")
      .def(
          "attach_firmware",
          [](py::object self, int drone, std::uint64_t seed) {
            const int i = self.cast<ModelHandle&>().AttachFirmware(drone, seed);
            return Ref(self, i);
          },
          py::arg("drone") = 0, py::arg("seed") = 1,
          "firmware for cf<drone> (full plant) before the first step");
  BindStepper(model);

  m.def(
      "crazyflie_mjcf",
      [](int n, double spacing) {
        cf::SwarmConfig sc;
        sc.n = n;
        sc.spacing = spacing;
        return cf::CrazyflieMjcf(sc);
      },
      py::arg("n") = 1, py::arg("spacing") = 0.5,
      "the full-plant MJCF of n Crazyflies on a line (CrazyflieMjcf)");
}
