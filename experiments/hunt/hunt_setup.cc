#include "experiments/hunt/hunt_setup.h"

#include "controllers/hunting/planner_params.h"
#include "src/io/provenance.h"
#include "src/sim/error.h"

namespace pg::hunt_exp {
namespace {

using S = HuntSetup;

void BindChoices(ParamBinding<S>& b) {
  b.BindChoice(
      "target.motion", {"static", "circle", "line"},
      "target hovers, flies a circle, or flies back and forth on a line",
      [](const S& s) -> std::string { return MotionName(s.motion); },
      [](S& s, const std::string& m) {
        s.motion = m == "circle" ? TargetMotion::kCircle
                   : m == "line" ? TargetMotion::kLine
                                 : TargetMotion::kStatic;
      });
  b.BindChoice(
      "hunt.controller", {"lqr", "firmware"},
      "lqr: seed's LQR tracker via send_setpoint; firmware: position loop "
      "via send_position_setpoint",
      [](const S& s) -> std::string {
        return s.path == ControlPath::kFirmware ? "firmware" : "lqr";
      },
      [](S& s, const std::string& c) {
        s.path = c == "firmware" ? ControlPath::kFirmware : ControlPath::kLqr;
      });
  b.BindChoice(
      "hunt.start", {"ring", "cluster"},
      "hunters start on a ring around the target or clustered on one side",
      [](const S& s) -> std::string {
        return s.cluster_start ? "cluster" : "ring";
      },
      [](S& s, const std::string& v) { s.cluster_start = v == "cluster"; });
}

}  // namespace

ParamBinding<HuntSetup> HuntParams() {
  ParamBinding<S> b;
  b.IncludeBase(hunt::PlannerParamBlock());
  BindChoices(b);
  b.Bind("target.z_m", &S::target_z, "m", {0.5, 5.0}, "target hover height");
  b.Bind("target.speed_m_s", &S::target_speed, "m/s", {0.0, 0.5},
         "target speed when moving");
  b.Bind("target.radius_m", &S::target_radius, "m", {0.05, 3.0},
         "circle radius / line half length");
  b.Bind("hunt.tolerance_m", &S::tolerance, "m", {0.01, 1.0},
         "vertex tolerance of encirclement");
  b.Bind("hunt.hold_s", &S::hold_s, "s", {0.0, 30.0},
         "the formation must hold this long to count as encircled");
  b.Bind("hunt.start_radius_m", &S::start_radius, "m", {0.5, 5.0},
         "radius of the hunters' start ring");
  b.Include(&S::aero, cf::AeroParamBlock().Only({"aero.downwash"}));
  b.Include(&S::engine, cf::EngineParamBlock());
  b.Include(&S::plant, cf::PlantParamBlock().Only({"crazyflie.mass_kg"}));
  b.Include(&S::positioning, cf::PositioningParamBlock());
  b.Renamed("target.z", "target.z_m")
      .Renamed("target.speed", "target.speed_m_s")
      .Renamed("target.radius", "target.radius_m")
      .Renamed("hunt.tolerance", "hunt.tolerance_m")
      .Renamed("hunt.start_radius", "hunt.start_radius_m")
      .Renamed("swarm.mass", "crazyflie.mass_kg");
  return b;
}

void ValidateHuntParams(const ParamSet& p) {
  const double lo = p.GetDouble("arena.z_min_m");
  const double hi = p.GetDouble("arena.z_max_m");
  if (!(lo < hi)) {
    throw Error("parameters 'arena.z_min_m' (" + FormatReadable(lo) +
                " m) and 'arena.z_max_m' (" + FormatReadable(hi) +
                " m): the lowest reference must be below the highest");
  }
}

const char* MotionName(TargetMotion m) {
  switch (m) {
    case TargetMotion::kCircle:
      return "circle";
    case TargetMotion::kLine:
      return "line";
    default:
      return "static";
  }
}

std::string SetupLabel(const HuntSetup& s) {
  std::string out =
      s.improvement ? "simultaneous" : "design " + std::to_string(s.design);
  out += std::string(", ") + MotionName(s.motion) + " target";
  out += s.avoidance ? ", avoidance on" : ", avoidance off";
  out += s.aero.downwash ? ", downwash on" : ", downwash off";
  return out;
}

}  // namespace pg::hunt_exp
