// --write-mjcf's core (src/sim/model_writer.h) and the model folder lookup
// (MjcfDir, src/sim/model.h).
#include "src/sim/model_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "src/sim/error.h"
#include "src/sim/model.h"
#include "src/sim/simulation.h"
#include "tests/error_of.h"
#include "tests/sim/test_models.h"

namespace pg {
namespace {

namespace fs = std::filesystem;
using test::ErrorOf;
using ::testing::HasSubstr;
using ::testing::Not;

// Starts a Simulation of `model` with a hook set; returns the MJCF the
// hook got (nullopt if Start did not stop with ModelWritten).
std::optional<ModelMjcf> WrittenOnStart(ModelPtr model) {
  ModelMjcf got;
  SetModelWriteHook([&got](const ModelMjcf& m) { got = m; });
  Simulation sim(std::move(model));
  bool stopped = false;
  try {
    sim.Start();
  } catch (const ModelWritten&) {
    stopped = true;
  }
  SetModelWriteHook(nullptr);
  if (!stopped) return std::nullopt;
  return got;
}

TEST(ModelWriter, UnchangedSelfContainedStringIsWrittenVerbatim) {
  SetModelWriteHook([](const ModelMjcf&) {});  // record the load
  const std::string xml = test::SliderXml();
  ModelPtr m = LoadModelString(xml, "slider");
  const auto got = WrittenOnStart(m);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->xml, xml);
  EXPECT_TRUE(got->exact);
}

TEST(ModelWriter, ChangedCopyIsWrittenWithItsCurrentValues) {
  SetModelWriteHook([](const ModelMjcf&) {});
  auto copy = CopyModel(LoadModelString(test::SliderXml(), "slider").get());
  copy->opt.timestep = 0.0025;  // a short decimal: 6 digits keep it
  copy->opt.integrator = mjINT_RK4;
  const auto got = WrittenOnStart(copy);
  ASSERT_TRUE(got.has_value());
  EXPECT_NE(got->xml, test::SliderXml());
  EXPECT_TRUE(got->exact);
  ModelPtr back = LoadModelString(got->xml, "written");
  EXPECT_EQ(back->opt.timestep, 0.0025);
  EXPECT_EQ(back->opt.integrator, mjINT_RK4);
  EXPECT_EQ(back->nu, 1);
  EXPECT_EQ(back->nsensor, 1);
}

TEST(ModelWriter, SaysWhenMujocosWriterCannotKeepAChange) {
  SetModelWriteHook([](const ModelMjcf&) {});
  auto copy = CopyModel(LoadModelString(test::SliderXml(), "slider").get());
  // 2.2.2 writes the geom's mass="1", from which the body's mass follows,
  // and 1/3 s with 6 significant digits
  copy->body_mass[1] = 1.75;
  const auto mass = WrittenOnStart(copy);
  ASSERT_TRUE(mass.has_value());
  EXPECT_FALSE(mass->exact);
  SetModelWriteHook([](const ModelMjcf&) {});
  auto step = CopyModel(LoadModelString(test::SliderXml(), "slider").get());
  step->opt.timestep = 1.0 / 3000.0;
  const auto digits = WrittenOnStart(step);
  ASSERT_TRUE(digits.has_value());
  EXPECT_FALSE(digits->exact);
}

TEST(ModelWriter, IncludesAreExpandedSoTheFileStandsAlone) {
  const fs::path dir = fs::temp_directory_path() / "pg_writer_include";
  fs::create_directories(dir);
  {
    std::ofstream part(dir / "part.xml");
    part << "<mujoco><body name=\"ball\"><freejoint/>"
            "<geom type=\"sphere\" size=\"0.1\" mass=\"0.3\"/></body>"
            "</mujoco>";
    std::ofstream top(dir / "top.xml");
    top << "<mujoco model=\"top\"><worldbody><include file=\"part.xml\"/>"
           "</worldbody></mujoco>";
  }
  SetModelWriteHook([](const ModelMjcf&) {});
  const auto got = WrittenOnStart(LoadModelFile((dir / "top.xml").string()));
  fs::remove_all(dir);
  ASSERT_TRUE(got.has_value());
  EXPECT_THAT(got->xml, Not(HasSubstr("include")));
  EXPECT_TRUE(got->exact);
  ModelPtr back = LoadModelString(got->xml, "written");  // no folder to read
  EXPECT_EQ(back->nbody, 2);
  EXPECT_DOUBLE_EQ(back->body_mass[1], 0.3);
}

TEST(ModelWriter, WithoutHookStartRunsAndNothingIsRecorded) {
  ModelPtr m = LoadModelString(test::SliderXml(), "slider");
  Simulation sim(m);
  EXPECT_NO_THROW(sim.Start());
  EXPECT_THAT(ErrorOf([&] { (void)ModelXml(m.get()); }),
              HasSubstr("not loaded while a model was to be written"));
}

TEST(MjcfDir, EnvironmentVariableFirstThenBesideTheExecutable) {
  const fs::path dir = fs::temp_directory_path() / "pg_mjcf_env";
  fs::create_directories(dir);
  setenv("PG_MJCF_DIR", dir.c_str(), 1);
  EXPECT_EQ(MjcfPath("a.xml"), dir.string() + "/a.xml");
  fs::remove_all(dir);
  const std::string msg = ErrorOf([] { MjcfDir(); });
  EXPECT_THAT(msg, HasSubstr("PG_MJCF_DIR='" + dir.string() + "'"));
  EXPECT_THAT(msg, HasSubstr("no such folder"));
  unsetenv("PG_MJCF_DIR");
  // the build tree links build/share/mujoco_playground/mjcf to mjcf/
  EXPECT_TRUE(fs::is_regular_file(MjcfPath("crazyflie2.xml")));
  EXPECT_NO_THROW(LoadModelFile(MjcfPath("crazyflie2.xml")));
}

}  // namespace
}  // namespace pg
