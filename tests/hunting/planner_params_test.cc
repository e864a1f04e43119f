// The planner's parameter block (planner_params.h): defaults from the
// configuration, choices held as enums (ParamBinding::BindChoice), the
// block on a derived configuration (IncludeBase), renamed keys.
#include "controllers/hunting/planner_params.h"

#include <gtest/gtest.h>

#include "tests/error_of.h"

namespace pg::hunt {
namespace {

using test::ErrorOf;

// an experiment's configuration extending the planner's
struct Scene : HuntPlannerConfig {
  double hover_m = 1.0;
};

ParamBinding<Scene> SceneParams() {
  ParamBinding<Scene> b;
  b.IncludeBase(PlannerParamBlock());
  b.Bind("scene.hover_m", &Scene::hover_m, "m", {0.0, 5.0}, "hover height");
  return b;
}

TEST(PlannerParamsTest, DefaultsAreTheConfigurations) {
  Scene d;
  d.hunters = 8;
  d.clear_orientation = false;
  d.orientation = SolidOrientation::kFaceDown;
  d.reassign.mode = ReassignMode::kLock;
  ParamSet p;
  SceneParams().Declare(p, d);
  EXPECT_EQ(p.GetInt("hunt.hunters"), 8);
  EXPECT_EQ(p.GetString("hunt.orientation"), "face_down");
  EXPECT_EQ(p.GetString("hunt.reassign"), "lock");
  EXPECT_EQ(p.GetDouble("avoid.distance_m"), d.flocking.d);
  const Scene s = SceneParams().Read(p);
  EXPECT_FALSE(s.clear_orientation);
  EXPECT_EQ(s.orientation, SolidOrientation::kFaceDown);
  EXPECT_EQ(s.reassign.mode, ReassignMode::kLock);
  EXPECT_EQ(s.hover_m, 1.0);
}

TEST(PlannerParamsTest, ChoicesAndNestedFieldsAreRead) {
  ParamSet p;
  SceneParams().Declare(p);
  EXPECT_EQ(p.GetString("hunt.orientation"), "clear");  // the default
  p.SetAssignment("hunt.orientation=vertex_up", "--set");
  p.SetAssignment("hunt.reassign=always", "--set");
  p.SetAssignment("arena.z_min_m=0.5", "--set");
  p.SetAssignment("avoid.c1_1_s2=4", "--set");
  p.SetAssignment("design2.alpha2=0.3", "--set");
  const Scene s = SceneParams().Read(p);
  EXPECT_FALSE(s.clear_orientation);
  EXPECT_EQ(s.orientation, SolidOrientation::kVertexUp);
  EXPECT_EQ(s.reassign.mode, ReassignMode::kAlways);
  EXPECT_EQ(s.arena.z_min, 0.5);
  EXPECT_EQ(s.flocking.c1, 4.0);
  EXPECT_EQ(s.alphas.alpha2, 0.3);
  EXPECT_NE(ErrorOf([&] { p.SetAssignment("hunt.hunters=5", "--set"); }), "");
  EXPECT_NE(ErrorOf([&] { p.SetAssignment("hunt.reassign=x", "--set"); }), "");
}

TEST(PlannerParamsTest, OldSpellingsNameTheNewKeys) {
  ParamSet p;
  SceneParams().Declare(p);
  for (const auto& [old_key, new_key] :
       {std::pair{"hunt.l", "hunt.l_m"},
        {"avoid.distance", "avoid.distance_m"},
        {"simultaneous.a_max", "simultaneous.a_max_m_s2"}}) {
    const std::string e =
        ErrorOf([&] { p.SetAssignment(std::string(old_key) + "=1", "--set"); });
    EXPECT_NE(e.find(std::string("'") + new_key + "'"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace pg::hunt
