// The Python module playground._core (pybind11): Crazyflie swarms and any
// MJCF model stepped in C++ with the GIL released, mjData as numpy views
// (no copy; a view keeps its simulation alive), and cflib's Commander and
// HighLevelCommander (controllers/crazyflie/cflib.h) on every drone.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "controllers/crazyflie/cflib.h"
#include "python/src/bindings.h"
#include "python/src/handles.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

namespace py = pybind11;
using pg::python::BindCflib;
using pg::python::CrazyflieRef;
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
