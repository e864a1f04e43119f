// The formation experiment's configuration checks, made before the run
// folder exists, each naming its key.
#include "experiments/formation/scenario.h"

#include <gtest/gtest.h>

#include <string>

#include "src/io/experiment.h"
#include "src/sim/error.h"

namespace pg::formation_exp {
namespace {

std::string ErrorFor(const std::vector<std::string>& sets) {
  ParamSet p;
  RunParamBlock().Declare(p, RunParams{1, 30.0});
  Declare(p);
  try {
    for (const std::string& s : sets) p.SetAssignment(s, "--set");
    Validate(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FormationScenario, ChecksNameTheirKeys) {
  EXPECT_EQ(ErrorFor({}), "");
  EXPECT_NE(ErrorFor({"formation.shape=square_cycle"}).find("formation.shape"),
            std::string::npos);
  EXPECT_EQ(ErrorFor({"formation.shape=square_cycle",
                      "formation.allow_nonrigid=true"}),
            "");
  EXPECT_NE(ErrorFor({"run.duration_s=10"}).find("run.duration_s"),
            std::string::npos);
  EXPECT_NE(ErrorFor({"sim.timestep_s=0.0003"}).find("sim.timestep_s"),
            std::string::npos);
  EXPECT_NE(ErrorFor({"formation.mode=containment", "containment.leaders=4",
                      "containment.followers=5"})
                .find("containment.followers"),
            std::string::npos);
  EXPECT_EQ(ErrorFor({"formation.mode=containment", "containment.leaders=3",
                      "containment.followers=12", "containment.levels=2"}),
            "");
}

}  // namespace
}  // namespace pg::formation_exp
