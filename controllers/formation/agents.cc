#include "controllers/formation/agents.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pg::formation {
namespace {

Eigen::Vector3d V(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

BearingAgents::BearingAgents(Graph graph, TargetTable targets,
                             BearingAgentConfig cfg)
    : graph_(std::move(graph)),
      targets_(std::move(targets)),
      cfg_(cfg),
      command_(graph_.agents(), Eigen::Vector3d::Zero()) {}

void BearingAgents::Command(int i, double, double, const cf::Report& self,
                            const std::vector<const cf::Report*>& neighbours,
                            cf::Commander& commander) {
  std::vector<NeighbourBearing> nbrs;
  bool complete = self.stamp_s >= 0;
  const Eigen::Vector3d me = V(self.position);
  for (size_t k = 0; k < neighbours.size() && complete; ++k) {
    if (neighbours[k]->stamp_s < 0) {
      complete = false;
      break;
    }
    Eigen::Vector3d e = V(neighbours[k]->position) - me;
    if (cfg_.planar) e.z() = 0;
    const double len = e.norm();
    if (len < 1e-6) continue;  // on top of each other: no bearing
    nbrs.push_back({e / len, targets_[i][k]});
  }
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (complete) v = BearingVelocity(nbrs, cfg_.gain_m_s);
  if (cfg_.planar) v.z() = cfg_.z_gain_1_s * (cfg_.height_m - me.z());
  command_[i] = v;
  commander.send_velocity_world_setpoint(v.x(), v.y(), v.z(), 0.0);
}

Point2 LeaderMotion::Apply(const Point2& start, const Point2& centre,
                           double tau_s) const {
  const double a = turn_rate_rad_s * tau_s;
  const double s =
      1.0 + breathe_fraction * std::sin(breathe_rate_rad_s * tau_s);
  const Point2 r = start - centre;
  const Point2 turned(std::cos(a) * r.x() - std::sin(a) * r.y(),
                      std::sin(a) * r.x() + std::cos(a) * r.y());
  return centre + Point2(drift_m_s[0], drift_m_s[1]) * tau_s + s * turned;
}

ContainmentAgents::ContainmentAgents(std::vector<Point2> leaders,
                                     std::vector<FollowerSlot> slots,
                                     RootChoice choice, LeaderMotion motion,
                                     double height_m)
    : leaders_(std::move(leaders)),
      centre_(Point2::Zero()),
      slots_(std::move(slots)),
      motion_(motion),
      height_(height_m) {
  for (const auto& p : leaders_) centre_ += p;
  centre_ /= static_cast<double>(leaders_.size());
  const size_t n = leaders_.size() + slots_.size();
  neighbours_.resize(n);
  setpoint_.assign(n, Point2(NAN, NAN));
  std::vector<Point2> planned = leaders_;
  for (const FollowerSlot& s : slots_) {
    neighbours_[s.agent] = {s.neighbours[0], s.neighbours[1], s.neighbours[2]};
    followers_.emplace_back(choice, s.planned);
    planned.push_back(s.planned);
  }
  min_planned_ = INFINITY;
  for (size_t a = 0; a < planned.size(); ++a) {
    for (size_t b = a + 1; b < planned.size(); ++b)
      min_planned_ = std::min(min_planned_, (planned[a] - planned[b]).norm());
  }
}

void ContainmentAgents::Command(int i, double t, double t0,
                                const cf::Report& self,
                                const std::vector<const cf::Report*>& nbrs,
                                cf::Commander& commander) {
  const int n = leaders();
  Point2 sp;
  if (i < n) {
    sp = motion_.Apply(leaders_[i], centre_, t - t0);
  } else {
    bool complete = self.stamp_s >= 0;
    for (const cf::Report* r : nbrs) complete &= r->stamp_s >= 0;
    if (!complete) return;  // keep the last command until reports arrive
    auto xy = [](const cf::Report& r) {
      return Point2(r.position[0], r.position[1]);
    };
    sp = followers_[i - n].Setpoint(xy(self), xy(*nbrs[0]), xy(*nbrs[1]),
                                    xy(*nbrs[2]));
    if (!std::isnan(setpoint_[i].x()))
      largest_jump_ = std::max(largest_jump_, (sp - setpoint_[i]).norm());
  }
  setpoint_[i] = sp;
  commander.send_position_setpoint(sp.x(), sp.y(), height_, 0.0);
}

}  // namespace pg::formation
