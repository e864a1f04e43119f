#include "controllers/payload/payload_mjcf.h"

#include <cmath>
#include <sstream>

namespace pg::payload {

std::string QuadName(int quad) {
  std::string name = std::to_string(quad + 1);
  name.insert(name.begin(), 'q');
  return name;
}
std::string RotorName(int quad, int rotor) {
  return QuadName(quad) + "_r" + std::to_string(rotor + 1);
}

namespace {

constexpr char kNoContact[] = " contype=\"0\" conaffinity=\"0\"";

std::string Num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string Vec(double a, double b, double c) {
  return Num(a) + " " + Num(b) + " " + Num(c);
}

void Header(std::ostringstream& x, const MjcfOptions& o) {
  x << "<mujoco model=\"payload_cross\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <option timestep=\"" << Num(o.timestep_s) << "\" integrator=\""
    << o.integrator << "\" gravity=\"0 0 -9.81\"/>\n"
    << "  <visual><global offwidth=\"" << o.offscreen_width << "\" offheight=\""
    << o.offscreen_height << "\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" "
       "rgb1=\".85 .85 .85\" rgb2=\".7 .7 .7\" width=\"512\" height=\"512\"/>\n"
    << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"10 10\"/>\n"
    << "  </asset>\n  <worldbody>\n"
    << "    <light pos=\"0 0 12\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"12 12 0.1\" "
       "material=\"grid\""
    << kNoContact << "/>\n"
    << "    <body name=\"target\" mocap=\"true\" pos=\""
    << Vec(o.target_m[0], o.target_m[1], o.target_m[2]) << "\">\n"
    << "      <geom type=\"sphere\" size=\"0.12\" rgba=\"0.1 0.8 0.1 0.5\""
    << kNoContact << "/>\n    </body>\n"
    << "    <body name=\"wind_arrow\" mocap=\"true\" pos=\"0 0 3\">\n"
    << "      <geom type=\"capsule\" fromto=\"0 0 0 1 0 0\" size=\"0.03\" "
       "rgba=\"0.2 0.4 1 0.8\""
    << kNoContact << "/>\n"
    << "      <geom type=\"sphere\" pos=\"1 0 0\" size=\"0.07\" "
       "rgba=\"0.2 0.4 1 0.8\""
    << kNoContact << "/>\n    </body>\n";
}

// one quadrotor drawn in the frame body, with its four rotor sites
void Quad(std::ostringstream& x, const QuadParams& q, const Attachment& a,
          int i) {
  const double l = q.arm_m, c = std::cos(a.yaw), s = std::sin(a.yaw);
  auto at = [&](double u, double v, double w) {
    return Vec(a.x + c * u - s * v, a.y + s * u + c * v, a.z + w);
  };
  const std::string yaw = "\" euler=\"0 0 " + Num(a.yaw) + "\"";
  x << "      <geom name=\"" << QuadName(i) << "\" type=\"box\" pos=\""
    << at(0, 0, 0) << yaw << " size=\"0.08 0.08 0.04\" rgba=\"0.2 0.2 "
    << "0.2 1\"" << kNoContact << "/>\n"
    << "      <geom type=\"capsule\" fromto=\"" << at(-l, 0, 0) << " "
    << at(l, 0, 0) << "\" size=\"0.015\" rgba=\".3 .3 .3 1\"" << kNoContact
    << "/>\n"
    << "      <geom type=\"capsule\" fromto=\"" << at(0, -l, 0) << " "
    << at(0, l, 0) << "\" size=\"0.015\" rgba=\".3 .3 .3 1\"" << kNoContact
    << "/>\n";
  const double rx[4] = {0, l, 0, -l}, ry[4] = {l, 0, -l, 0};
  // the rotor disks are the rotor sites (a site costs less than a geom)
  for (int k = 0; k < 4; ++k) {
    const char* rgba = k == 0 ? "0.9 0.2 0.2 0.6" : "0.6 0.6 0.6 0.6";
    x << "      <site name=\"" << RotorName(i, k) << "\" type=\"cylinder\" "
      << "pos=\"" << at(rx[k], ry[k], 0.03) << yaw << " size=\"" << Num(0.4 * l)
      << " 0.005\" rgba=\"" << rgba << "\"/>\n";
  }
}

}  // namespace

std::string PayloadMjcf(const QuadParams& q, const FrameParams& f,
                        const MjcfOptions& o) {
  const CoupledBody body = MakeCoupledBody(q, f, f.payload_mass_kg);
  const auto& s = f.payload_size_m;
  const auto& c = body.payload_offset_m;
  const auto& fi = body.full_inertia_kg_m2;
  std::ostringstream x;
  Header(x, o);
  x << "    <body name=\"frame\" pos=\"0 0 1\">\n"
    << "      <freejoint name=\"frame\"/>\n"
    << "      <inertial pos=\"0 0 0\" mass=\"" << Num(body.mass_kg)
    << "\" fullinertia=\"" << Vec(fi[0], fi[1], fi[2]) << " "
    << Vec(fi[3], fi[4], fi[5]) << "\"/>\n"
    << "      <geom type=\"box\" pos=\"" << Vec(c[0], c[1], c[2])
    << "\" size=\"" << Vec(s[0] / 2, s[1] / 2, s[2] / 2)
    << "\" rgba=\"0.8 0.55 0.2 1\"" << kNoContact << "/>\n";
  for (const Attachment& a : body.attachments) {
    x << "      <geom type=\"capsule\" fromto=\"" << Vec(c[0], c[1], c[2])
      << " " << Vec(a.x, a.y, a.z) << "\" size=\"0.025\" rgba=\"0.5 0.5 "
      << "0.55 1\"" << kNoContact << "/>\n";
  }
  for (size_t i = 0; i < body.attachments.size(); ++i) {
    Quad(x, q, body.attachments[i], static_cast<int>(i));
  }
  x << "    </body>\n  </worldbody>\n  <actuator>\n";
  for (size_t i = 0; i < body.attachments.size(); ++i) {
    for (int k = 0; k < 4; ++k) {
      x << "    <general name=\"" << RotorName(static_cast<int>(i), k)
        << "\" joint=\"frame\" gear=\"0 0 0 0 0 0\" dyntype=\"filter\" "
           "dynprm=\""
        << Num(q.rotor_tau_s)
        << "\" gainprm=\"0\" ctrllimited=\"true\" ctrlrange=\""
        << Num(q.rotor_min_rad_s) << " " << Num(q.rotor_max_rad_s) << "\"/>\n";
    }
  }
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

}  // namespace pg::payload
