// Who follows whom in multi-level containment (seed 002, section 4.1 and
// 4.2): level 1 fills the leaders' fan triangles (Algorithms 1-2, nearest
// triangle); each level-k triangle holding two followers splits into five
// for level k+1. Followers are taken in index order level by level. A
// follower's neighbours are the three agents of its triangle; its set-point
// is computed from their positions alone (ContainmentFollower).
// Agents are numbered leaders first (0..N-1), then followers (N..N+M-1).
#ifndef CONTROLLERS_FORMATION_CONTAINMENT_PLAN_H_
#define CONTROLLERS_FORMATION_CONTAINMENT_PLAN_H_

#include <vector>

#include "controllers/formation/containment.h"

namespace pg::formation {

struct FollowerSlot {
  int agent = 0;          // the follower's agent index
  int level = 1;          // 1, 2, ...
  Triangle neighbours{};  // agent indices of its triangle
  // the root of its triangle's P' it takes at planning time [m]: the two
  // followers of one triangle take different roots (least total distance)
  Point2 planned = Point2::Zero();
};

// Followers the first `levels` levels hold for n leaders: 2 (n - 2) (1 + 5
// + ... + 5^(levels-1)).
int ContainmentCapacity(int leaders, int levels);

// Plans m followers (leaders' and followers' initial positions given):
// throws pg::Error when m exceeds the capacity of `levels` levels or does
// not need the last level.
std::vector<FollowerSlot> PlanContainment(const std::vector<Point2>& leaders,
                                          const std::vector<Point2>& followers,
                                          int levels);

enum class RootChoice {
  kNearestToSelf,  // the seed's step 6: the root nearer the follower
  kContinuous,     // ours: the root nearer the last set-point (no swaps)
};

// One follower's law; its only state is its last set-point.
class ContainmentFollower {
 public:
  // `planned`: the slot's planned root, where kContinuous starts.
  ContainmentFollower(RootChoice choice, const Point2& planned)
      : choice_(choice), last_(planned) {}
  // The set-point [m] from the follower's own position and its three
  // neighbours' positions.
  Point2 Setpoint(const Point2& self, const Point2& a, const Point2& b,
                  const Point2& c);

 private:
  RootChoice choice_;
  Point2 last_;
};

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_CONTAINMENT_PLAN_H_
