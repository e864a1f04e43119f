// The two decentralised laws of seed 002 as host-side agents (AgentLaw):
//   BearingAgents: law (3.6) from the bearings to the neighbours, sent as
//     velocity set-points (send_velocity_world_setpoint); a planar formation
//     holds its height with vz = k_z (h - z).
//   ContainmentAgents: leaders fly a polygon along a path only they know
//     (rotation, breathing, drift), sent as position set-points; followers
//     send the Gauss-Lucas root of their triangle (section 4.2.3).
// Agents read their reports (cf::Telemetry) only; world frame, m, m/s.
#ifndef CONTROLLERS_FORMATION_AGENTS_H_
#define CONTROLLERS_FORMATION_AGENTS_H_

#include <array>
#include <vector>

#include "controllers/formation/bearing_law.h"
#include "controllers/formation/containment_plan.h"
#include "controllers/formation/formation_host.h"

namespace pg::formation {

struct BearingAgentConfig {
  double gain_m_s = 0.3;  // speed per unit of eq. (3.6)
  bool planar = false;    // hold height_m instead of the law's z
  double height_m = 0.8;
  double z_gain_1_s = 1.0;
};

class BearingAgents : public AgentLaw {
 public:
  BearingAgents(Graph graph, TargetTable targets, BearingAgentConfig cfg);
  const std::vector<int>& Neighbours(int i) const override {
    return graph_.neighbours(i);
  }
  void Command(int i, double t, double t0, const cf::Report& self,
               const std::vector<const cf::Report*>& neighbours,
               cf::Commander& commander) override;
  // agent i's last commanded velocity [m/s, world] (zero before the law)
  const Eigen::Vector3d& command(int i) const { return command_[i]; }
  const Graph& graph() const { return graph_; }

 private:
  Graph graph_;
  TargetTable targets_;
  BearingAgentConfig cfg_;
  std::vector<Eigen::Vector3d> command_;
};

// The leaders' path (known to the leaders alone): the polygon turns about
// its centre, breathes and drifts; tau is the time since the law started.
struct LeaderMotion {
  double turn_rate_rad_s = 0.15;
  double breathe_fraction = 0.2;  // scale 1 + f sin(w tau)
  double breathe_rate_rad_s = 0.4;
  std::array<double, 2> drift_m_s{0.05, 0.0};
  Point2 Apply(const Point2& start, const Point2& centre, double tau_s) const;
};

class ContainmentAgents : public AgentLaw {
 public:
  // leaders 0..N-1 start at `leaders` (the law's start), followers take
  // `slots` (agent indices N..); all fly at height_m.
  ContainmentAgents(std::vector<Point2> leaders,
                    std::vector<FollowerSlot> slots, RootChoice choice,
                    LeaderMotion motion, double height_m);
  const std::vector<int>& Neighbours(int i) const override {
    return neighbours_[i];
  }
  void Command(int i, double t, double t0, const cf::Report& self,
               const std::vector<const cf::Report*>& neighbours,
               cf::Commander& commander) override;
  int leaders() const { return static_cast<int>(leaders_.size()); }
  // the last set-point sent to agent i [m] (NaN before the law)
  const Point2& setpoint(int i) const { return setpoint_[i]; }
  // the closest two planned set-points (and leader starts) [m]
  double min_planned_separation_m() const { return min_planned_; }
  // the largest change of a follower's set-point between host periods [m]
  double largest_jump_m() const { return largest_jump_; }

 private:
  std::vector<Point2> leaders_;
  Point2 centre_;
  std::vector<FollowerSlot> slots_;
  std::vector<ContainmentFollower> followers_;
  LeaderMotion motion_;
  double height_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<Point2> setpoint_;
  double largest_jump_ = 0;
  double min_planned_ = 0;
};

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_AGENTS_H_
