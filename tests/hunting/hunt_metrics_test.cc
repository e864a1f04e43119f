// The hunt's metrics, trajectory rows and decorations (hunt_metrics.h,
// hunt_trace.h, hunt_decor.h) on a scripted view: hunters placed at known
// offsets from their vertices, against the closed forms.
#include "controllers/hunting/hunt_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/hunting/hunt_decor.h"
#include "controllers/hunting/hunt_trace.h"

namespace pg::hunt {
namespace {

using Vec = Eigen::Vector3d;

// four hunters on a tetrahedron around a target at (0, 0, 1.2), each
// offset from its assigned vertex by offset[i]
class ScriptedView : public HuntView {
 public:
  ScriptedView() : planner_(Config()), offset_(4, Vec::Zero()) {
    const std::vector<Vec> v = planner_.Vertices(target_);
    planner_.Start(0.0, v, target_);
    planner_.Update(0.0, v, std::vector<Vec>(4, Vec::Zero()), target_,
                    Vec::Zero());
  }
  static HuntPlannerConfig Config() {
    HuntPlannerConfig c;
    c.avoidance = false;
    return c;
  }
  int hunters() const override { return 4; }
  const HuntPlanner& planner() const override { return planner_; }
  bool hunting() const override { return true; }
  Vec Position(int i) const override {
    if (i == 4) return target_;
    return planner_.Vertices(target_)[planner_.assignment()[i]] + offset_[i];
  }
  Vec target_{0.0, 0.0, 1.2};
  HuntPlanner planner_;
  std::vector<Vec> offset_;
};

TEST(HuntMetricsTest, HuntersWithinToleranceEncircleAtOnce) {
  ScriptedView view;
  for (auto& o : view.offset_) o = Vec(0.05, 0.0, 0.0);
  HuntMetrics m({4, 0.1, 2.0, 3.0});
  for (int k = 0; k <= 300; ++k) m.Sample(view, 3.0 + 0.01 * k);  // 3 s
  const HuntSummary s = m.Summary(view);
  EXPECT_TRUE(s.encircled);
  EXPECT_NEAR(s.encircle_time_s, 0.0, 1e-12);  // from the start of hunting
  EXPECT_TRUE(s.formed_at_end);
  EXPECT_NEAR(s.final_error_mean_m, 0.05, 1e-12);
  EXPECT_NEAR(s.arrival_spread_s, 0.0, 1e-12);
  // the closest pair is a hunter and the target: |l u + 0.05 x| with
  // |u| = 1, within 0.05 of l = 0.6 (edges are 0.98 m)
  EXPECT_NEAR(s.min_distance_m, 0.6, 0.05);
  EXPECT_NEAR(s.simulated_s, 6.0, 1e-12);
}

TEST(HuntMetricsTest, OneHunterOffItsVertexIsTheWorst) {
  ScriptedView view;
  view.offset_[2] = Vec(0.0, 0.0, 0.2);
  HuntMetrics m({4, 0.1, 0.0, 0.0});
  m.Sample(view, 1.0);
  const HuntSummary s = m.Summary(view);
  EXPECT_FALSE(s.encircled);
  EXPECT_FALSE(s.formed_at_end);
  EXPECT_EQ(s.worst_hunter, 2);
  EXPECT_NEAR(s.final_error_max_m, 0.2, 1e-12);
  EXPECT_NEAR(s.final_error_mean_m, 0.05, 1e-12);
  EXPECT_TRUE(std::isnan(s.arrival_spread_s));  // hunter 2 never arrived
  EXPECT_EQ(SummaryCells(s)[3], "-");
}

TEST(HuntMetricsTest, CollisionsAreStartsOfContact) {
  HuntMetrics m({4, 0.1, 0.0, 0.0});
  for (int c : {0, 1, 1, 0, 2, 3, 0, 0, 1}) m.StepContacts(c);
  ScriptedView view;
  EXPECT_EQ(m.Summary(view).collisions, 3);
}

TEST(HuntTraceTest, RowsMatchTheColumns) {
  ScriptedView view;
  view.offset_[1] = Vec(0.03, 0.04, 0.0);
  HuntMetrics m({4, 0.1, 0.0, 0.0});
  m.Sample(view, 0.5);
  HuntTrace trace(4);
  std::vector<double> row;
  trace.Row(view, m, 0.5, row);
  const std::vector<std::string> c = trace.Columns();
  ASSERT_EQ(row.size(), c.size());
  ASSERT_EQ(c.size(), 7u + 4u * 11u);
  EXPECT_EQ(c[0], "t_s");
  EXPECT_EQ(c[7 + 11 + 10], "h1_err_m");
  EXPECT_NEAR(row[7 + 11 + 10], 0.05, 1e-12);  // the 3-4-5 offset
}

TEST(HuntDecorTest, GhostEdgesUntilFormed) {
  ScriptedView view;
  // no model: the scene's geom buffer is given by hand
  mjvScene scene;
  mjv_defaultScene(&scene);
  scene.maxgeom = 64;
  std::vector<mjvGeom> geoms(64);
  scene.geoms = geoms.data();
  scene.ngeom = 0;
  DrawHunt(view, false, &scene);
  EXPECT_EQ(scene.ngeom, 4 + 6);  // vertex markers + tetrahedron edges
  scene.ngeom = 0;
  scene.maxgeom = 5;  // full: the rest is dropped, nothing overruns
  DrawHunt(view, true, &scene);
  EXPECT_EQ(scene.ngeom, 5);
}

}  // namespace
}  // namespace pg::hunt
