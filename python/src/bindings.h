// Shared by the module's files: pybind11 with numpy and the STL, the
// opaque list of Poly4D pieces (cflib's trajectory memory is appended to in
// place), and the cflib bindings (bind_cflib.cc).
#ifndef PYTHON_SRC_BINDINGS_H_
#define PYTHON_SRC_BINDINGS_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl_bind.h>

#include <vector>

#include "controllers/crazyflie/cflib.h"
#include "controllers/crazyflie/firmware.h"

PYBIND11_MAKE_OPAQUE(std::vector<pg::cf::cflib::Poly4D>)

namespace pg::python {

// cflib's Crazyflie on one drone; `owner` (the Python Swarm or Model)
// keeps the simulation alive.
struct CrazyflieRef {
  pybind11::object owner;
  cf::cflib::Crazyflie* cf;
  cf::CrazyflieFirmware* fw;
};

// Commander, HighLevelCommander, Poly4D, TrajectoryMemory, Crazyflie
void BindCflib(pybind11::module_& m);

}  // namespace pg::python

#endif  // PYTHON_SRC_BINDINGS_H_
