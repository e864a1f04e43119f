#include "controllers/crazyflie/crazyflie_mjcf.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "controllers/crazyflie/mixer.h"
#include "controllers/crazyflie/thrust_map.h"
#include "src/sim/error.h"

namespace pg::cf {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// all 17 digits: MuJoCo clamps to the same double as cf::Rotors
std::string Exact(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string Vec(std::initializer_list<double> v) {
  std::string out;
  for (double x : v) {
    if (!out.empty()) out += ' ';
    out += Num(x);
  }
  return out;
}

// visual geoms: no collisions, no mass
constexpr const char* kVis =
    R"( contype="0" conaffinity="0" group="1" mass="0")";

// render-only geoms of drone `n`: board, battery, arms, motors, rotor discs
// and the LED ring (massless, never in contact)
void WriteVisuals(std::ostringstream& x, const std::string& n,
                  const DroneSpec& d) {
  x << "      <geom name=\"" << n
    << "_board\" type=\"box\" size=\"0.015 0.015 0.002\""
       " pos=\"0 0 0.002\" rgba=\"0.15 0.15 0.15 1\""
    << kVis << "/>\n";
  x << "      <geom name=\"" << n
    << "_battery\" type=\"box\" size=\"0.013 0.009 0.0035\""
       " pos=\"0 0 -0.0045\" rgba=\"0.8 0.8 0.8 1\""
    << kVis << "/>\n";
  const auto mp = MotorPositions();
  const auto spin = MotorSpin();
  for (int k = 0; k < 4; ++k) {
    const double mx = mp[k][0], my = mp[k][1];
    const bool front = mx > 0;
    const std::string arm_rgba = front ? "0.7 0.1 0.1 1" : "0.2 0.2 0.2 1";
    x << "      <geom name=\"" << n << "_arm" << k + 1
      << "\" type=\"capsule\" size=\"0.0025\""
      << " fromto=\"" << Vec({0, 0, 0, mx, my, 0}) << "\" rgba=\"" << arm_rgba
      << "\"" << kVis << "/>\n";
    x << "      <geom name=\"" << n << "_motor" << k + 1
      << "\" type=\"cylinder\""
      << " size=\"0.0045 0.008\" pos=\"" << Vec({mx, my, 0.0})
      << "\" rgba=\"0.6 0.6 0.6 1\"" << kVis << "/>\n";
    const std::string prop_rgba =
        spin[k] > 0 ? "0.1 0.1 0.1 0.45" : "0.9 0.9 0.9 0.45";
    x << "      <geom name=\"" << n << "_prop" << k + 1
      << "\" type=\"cylinder\" size=\"" << Vec({kPropRadius, 0.0005})
      << "\" pos=\"" << Vec({mx, my, 0.009}) << "\" rgba=\"" << prop_rgba
      << "\"" << kVis << "/>\n";
  }
  // LED ring: eight lamps on a 22 mm circle
  const auto& c = d.led_rgba;
  for (int j = 0; j < 8; ++j) {
    const double a = j * std::numbers::pi / 4.0 + std::numbers::pi / 8.0;
    x << "      <geom name=\"" << n << "_led" << j
      << "\" type=\"sphere\" size=\"0.0028\" pos=\""
      << Vec({0.022 * std::cos(a), 0.022 * std::sin(a), 0.006}) << "\" rgba=\""
      << Vec({c[0], c[1], c[2], c[3]}) << "\"" << kVis << "/>\n";
  }
}

void WriteDrone(std::ostringstream& x, int i, const DroneSpec& d, double mass,
                bool visuals, const std::array<double, 6>& in) {
  const std::string n = DroneName(i);
  const double h = d.yaw_deg * std::numbers::pi / 360.0;
  x << "    <body name=\"" << n << "\" pos=\""
    << Vec({d.pos[0], d.pos[1], d.pos[2]}) << "\" quat=\""
    << Vec({std::cos(h), 0, 0, std::sin(h)}) << "\">\n";
  x << "      <freejoint name=\"" << n << "_root\"/>\n";
  x << "      <inertial pos=\"0 0 0\" mass=\"" << Num(mass)
    << "\" fullinertia=\"" << Vec({in[0], in[1], in[2], in[3], in[4], in[5]})
    << "\"/>\n";
  // collision: one box around frame and rotors
  x << "      <geom name=\"" << n
    << "_collision\" type=\"box\" size=\"0.05 0.05 0.015\""
       " rgba=\"1 1 1 0\" group=\"3\" mass=\"0\" contype=\"1\" "
       "conaffinity=\"1\""
       " friction=\"0.8 0.005 0.0001\"/>\n";
  if (visuals) WriteVisuals(x, n, d);
  const auto mp = MotorPositions();
  for (int k = 0; k < 4; ++k) {
    x << "      <site name=\"" << MotorName(i, k + 1) << "\" pos=\""
      << Vec({mp[k][0], mp[k][1], 0.009})
      << "\" size=\"0.002\" group=\"4\"/>\n";
  }
  x << "      <site name=\"" << n
    << "_imu\" pos=\"0 0 0\" size=\"0.003\" group=\"4\"/>\n";
  x << "    </body>\n";
}

// every drone with the floor, then every pair of drones, in the order of
// the broadphase; friction is the max of the geoms' (floor 1, drone 0.8),
// solref / solimp the defaults both geoms have, as the dynamic mixing gives
void WriteContactPairs(std::ostringstream& x, int n, bool floor) {
  x << "  <contact>\n";
  for (int i = 0; floor && i < n; ++i) {
    x << "    <pair geom1=\"floor\" geom2=\"" << DroneName(i)
      << "_collision\" condim=\"3\" friction=\"1 1 0.005 0.0001 0.0001\"/>\n";
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      x << "    <pair geom1=\"" << DroneName(i) << "_collision\" geom2=\""
        << DroneName(j)
        << "_collision\" condim=\"3\" friction=\"0.8 0.8 0.005 0.0001 "
           "0.0001\"/>\n";
    }
  }
  x << "  </contact>\n";
}

// PWM motors (SwarmConfig::pwm_motors): the stateless placeholders first,
// as MuJoCo 2.2.2 wants stateless actuators before stateful ones
void WritePwmMotors(std::ostringstream& x, const SwarmConfig& cfg, int n) {
  const auto spin = MotorSpin();
  const auto& map = cfg.thrust_map;
  for (int i = 0; i < n; ++i) {
    for (int k = 1; k <= 4; ++k) {
      x << "    <general name=\"" << MotorName(i, k) << "\" site=\""
        << MotorName(i, k)
        << "\" gaintype=\"fixed\" gainprm=\"0\" biastype=\"none\"/>\n";
    }
  }
  std::string dyn;
  if (cfg.motor_tau > 0.0) {
    dyn = " dyntype=\"filter\" dynprm=\"" + Exact(cfg.motor_tau) + "\"";
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      const std::string site = MotorName(i, k + 1);
      const std::string gear =
          Vec({0, 0, 1, 0, 0, -spin[k] * cfg.thrust_to_torque});
      x << "    <general name=\"" << site << "_pwm2\" site=\"" << site << "\""
        << dyn << " gaintype=\"fixed\" gainprm=\"" << Exact(map[0])
        << "\" biastype=\"none\" ctrllimited=\"true\" ctrlrange=\"0 "
        << Exact(kPwmMax * kPwmMax) << "\" gear=\"" << gear << "\"/>\n";
      x << "    <general name=\"" << site << "_pwm\" site=\"" << site << "\""
        << dyn << " gaintype=\"fixed\" gainprm=\"" << Exact(map[1])
        << "\" biastype=\"affine\" biasprm=\"" << Exact(map[2])
        << " 0 0\" ctrllimited=\"true\" ctrlrange=\"0 " << Exact(kPwmMax)
        << "\" gear=\"" << gear << "\"/>\n";
    }
  }
}

}  // namespace

std::string DroneName(int i) { return "cf" + std::to_string(i); }
std::string MotorName(int i, int k) {
  return DroneName(i) + "_m" + std::to_string(k);
}
std::string SensorName(int i, const std::string& what) {
  return DroneName(i) + "_" + what;
}

std::array<double, 4> LedColour(int i) {
  // hue walk by the golden ratio, full saturation, HSV to RGB
  const double hue = std::fmod(0.58 + 0.6180339887 * i, 1.0) * 6.0;
  const double f = hue - std::floor(hue);
  const double v[6][3] = {{1, f, 0},     {1 - f, 1, 0}, {0, 1, f},
                          {0, 1 - f, 1}, {f, 0, 1},     {1, 0, 1 - f}};
  const int s = static_cast<int>(hue) % 6;
  return {v[s][0], v[s][1], v[s][2], 1.0};
}

std::vector<DroneSpec> ResolveDrones(const SwarmConfig& cfg) {
  if (!cfg.drones.empty()) return cfg.drones;
  if (cfg.n < 1)
    throw Error("CrazyflieMjcf: need at least one drone, got n=" +
                std::to_string(cfg.n));
  std::vector<DroneSpec> out(cfg.n);
  for (int i = 0; i < cfg.n; ++i) {
    out[i].pos = {cfg.spacing * i, 0.0, kRestHeight};
    out[i].led_rgba = LedColour(i);
  }
  return out;
}

std::string CrazyflieMjcf(const SwarmConfig& cfg) {
  if (cfg.integrator != "Euler" && cfg.integrator != "RK4" &&
      cfg.integrator != "implicit") {
    throw Error("CrazyflieMjcf: integrator '" + cfg.integrator +
                "' is not one of Euler, RK4, implicit");
  }
  if (!(cfg.timestep > 0.0))
    throw Error("CrazyflieMjcf: timestep must be positive");
  if (!(cfg.mass > 0.0)) throw Error("CrazyflieMjcf: mass must be positive");
  if (cfg.motor_tau < 0.0) throw Error("CrazyflieMjcf: motor_tau must be >= 0");
  if (cfg.pwm_motors && !cfg.rotor_actuators) {
    throw Error("CrazyflieMjcf: pwm_motors needs rotor_actuators");
  }
  const std::vector<DroneSpec> drones = ResolveDrones(cfg);

  std::ostringstream x;
  x << "<mujoco model=\"" << cfg.model_name << "\">\n";
  x << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
  x << "  <option timestep=\"" << Num(cfg.timestep) << "\" integrator=\""
    << cfg.integrator << "\" gravity=\"0 0 " << Num(-kGravity) << "\""
    << (cfg.explicit_contacts ? " collision=\"predefined\"" : "") << "/>\n";
  // room for every drone resting on the floor (4 box corners each) and for
  // drone-drone contacts: 2.2.2's default of 100 contacts fills at ~25 drones.
  // A resting drone takes 16 constraint rows (4 contacts, condim 3:
  // pyramidal, 4 rows each); 2.2.2's mjData holds njmax^2 numbers (efc_AR,
  // 12 bytes each), so 60 rows per drone overflowed its arena at 202
  // drones. Beyond 22 drones: 20 rows per drone and 1000 for drone-drone
  // contacts (a full table is the fatal CNSTRFULL warning, never silent).
  const int n = static_cast<int>(drones.size());
  const int nconmax =
      cfg.nconmax > 0 ? cfg.nconmax : std::max(100, 12 * n + 20);
  const int njmax = cfg.njmax > 0
                        ? cfg.njmax
                        : std::max(500, std::min(60 * n + 100, 20 * n + 1000));
  x << "  <size nconmax=\"" << nconmax << "\" njmax=\"" << njmax << "\"/>\n";
  x << "  <visual><global offwidth=\"1280\" offheight=\"720\"/></visual>\n";
  x << "  <asset>\n"
       "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" "
       "width=\"256\""
       " height=\"256\" rgb1=\"0.55 0.7 0.9\" rgb2=\"0.15 0.2 0.3\"/>\n";
  x << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" "
       "width=\"256\" height=\"256\""
       " rgb1=\"0.25 0.27 0.3\" rgb2=\"0.32 0.34 0.37\"/>\n"
       "    <material name=\"grid\" texture=\"grid\" texrepeat=\"10 10\"/>\n"
       "  </asset>\n";
  x << "  <worldbody>\n";
  x << "    <light name=\"sun\" pos=\"0 0 5\" dir=\"0 0 -1\" "
       "directional=\"true\"/>\n";
  if (cfg.floor) {
    x << "    <geom name=\"floor\" type=\"plane\" size=\"10 10 0.1\" "
         "material=\"grid\""
         " contype=\"1\" conaffinity=\"1\"/>\n";
  }
  for (const std::string& cam : cfg.cameras) x << "    " << cam << "\n";
  if (!cfg.extra_worldbody_xml.empty()) x << cfg.extra_worldbody_xml << "\n";
  for (size_t i = 0; i < drones.size(); ++i)
    WriteDrone(x, static_cast<int>(i), drones[i], cfg.mass, cfg.visuals,
               cfg.inertia);
  x << "  </worldbody>\n";
  if (cfg.explicit_contacts) WriteContactPairs(x, n, cfg.floor);

  // actuators: stateless extras first, then the drones' motors
  const double fmax = MaxMotorThrust();
  const auto spin = MotorSpin();
  x << "  <actuator>\n";
  if (!cfg.extra_actuator_xml.empty()) x << cfg.extra_actuator_xml << "\n";
  if (cfg.rotor_actuators && cfg.pwm_motors) WritePwmMotors(x, cfg, n);
  for (size_t i = 0;
       cfg.rotor_actuators && !cfg.pwm_motors && i < drones.size(); ++i) {
    for (int k = 0; k < 4; ++k) {
      const std::string name = MotorName(static_cast<int>(i), k + 1);
      // a counter-clockwise rotor pushes the body clockwise: torque -z
      const double yaw_gear = -spin[k] * cfg.thrust_to_torque;
      x << "    <general name=\"" << name << "\" site=\"" << name << "\"";
      if (cfg.motor_tau > 0.0) {
        x << " dyntype=\"filter\" dynprm=\"" << Num(cfg.motor_tau) << "\"";
      }
      x << " gaintype=\"fixed\" gainprm=\"1\" biastype=\"none\" "
           "ctrllimited=\"true\""
        << " ctrlrange=\"0 " << Exact(fmax) << "\" gear=\""
        << Vec({0, 0, 1, 0, 0, yaw_gear}) << "\"/>\n";
    }
  }
  x << "  </actuator>\n";

  x << "  <sensor>\n";
  for (size_t i = 0; i < drones.size(); ++i) {
    const int id = static_cast<int>(i);
    const std::string site = DroneName(id) + "_imu";
    x << "    <gyro name=\"" << SensorName(id, "gyro") << "\" site=\"" << site
      << "\"/>\n";
    if (cfg.accelerometers) {
      x << "    <accelerometer name=\"" << SensorName(id, "acc") << "\" site=\""
        << site << "\"/>\n";
    }
    x << "    <framequat name=\"" << SensorName(id, "quat")
      << "\" objtype=\"site\" objname=\"" << site << "\"/>\n";
    x << "    <framepos name=\"" << SensorName(id, "pos")
      << "\" objtype=\"site\" objname=\"" << site << "\"/>\n";
  }
  x << "  </sensor>\n";
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace pg::cf
