// arm_lpv: seed 004's gain-scheduled LPV controller for the arm. Identifies
// the quasi-LPV model's constants from MuJoCo, maps theta_1..16 to 1-4
// principal components, solves the polytopic mixed S/KS LMIs with SDPA for
// each, checks the chosen design (frozen grid, recorded trajectories, L2
// gain against gamma) and compares it with the manufacturer's PD and
// computed torque on the seed's motion, nominal and perturbed.
#include <chrono>

#include "controllers/arm/computed_torque.h"
#include "controllers/arm/lpv_controller.h"
#include "experiments/arm_lpv/study.h"
#include "src/io/experiment.h"
#include "src/io/provenance.h"
#include "src/sim/model.h"

namespace pg {
namespace {

void Declare(ParamSet& p) {
  p.AddInt("lpv.components", 3, "PCA components the controller uses", 1, 4);
  p.AddChoice("lpv.polytope", "data_hull", {"data_hull", "box"},
              "where the vertex LMIs are imposed");
  p.AddDouble("lpv.pole_radius_radps", 400, "closed-loop poles within", 50,
              2000);
  p.AddDouble("lpv.actuator_tau_s", 1.0 / 300, "torque filter", 1e-3, 0.05);
  p.AddInt("check.grid_per_axis", 5, "frozen-parameter grid per axis", 3, 9);
  p.AddDouble("robust.forearm_mass_factor", 1.2,
              "forearm and beyond heavier by", 1.0, 3.0);
  p.AddDouble("robust.friction_factor", 2.0,
              "joint dry friction times the MJCF's", 0.0, 10.0);
}

arm::LpvDesignOptions DesignOptions(const ParamSet& p) {
  arm::LpvDesignOptions o;
  o.components = static_cast<int>(p.GetInt("lpv.components"));
  o.pole_radius = p.GetDouble("lpv.pole_radius_radps");
  o.actuator_tau = p.GetDouble("lpv.actuator_tau_s");
  const std::string& poly = p.GetString("lpv.polytope");
  o.polytope = poly == "box" ? arm::LpvDesignOptions::Polytope::kBox
                             : arm::LpvDesignOptions::Polytope::kDataHull;
  return o;
}

void Run(RunContext& ctx) {
  const ModelPtr model = LoadModelFile(MjcfPath("pingpong_arm.xml"));
  const arm::LpvDesignOptions o = DesignOptions(ctx.params);
  const arm::LpvArmConstants b =
      arm::IdentifyLpvConstants(model.get(), Eigen::Vector3d::Zero());
  ctx.metrics["constants"] = {{"b3", b.b3},
                              {"b5", b.b5},
                              {"b6", b.b6},
                              {"b7", b.b7},
                              {"m22", b.m22},
                              {"m33", b.m33},
                              {"m23", b.m23},
                              {"a23", b.a23},
                              {"g2", b.g2},
                              {"g3", b.g3},
                              {"mass_residual", b.mass_residual}};
  arm_lpv::StudyComponents(b, o, ctx.folder, ctx.metrics);
  const auto t0 = std::chrono::steady_clock::now();
  auto design =
      std::make_shared<const arm::LpvDesign>(arm::SynthesizePolytopic(b, o));
  ctx.metrics["design"] = {
      {"components", o.components},
      {"gamma", design->gamma},
      {"solver_status", design->solve.status},
      {"solve_s", design->solve.seconds},
      {"vertices", design->vertices},
      {"refinement_rounds", design->refinement_rounds},
      {"data_points", design->data_points},
      {"data_worst_eigenvalue", design->data_worst_eigenvalue},
      {"synthesis_s",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
           .count()}};
  const auto pd = [](auto r) {
    return std::make_shared<arm::ManufacturerPd>(r);
  };
  const auto ct = [](auto r) {
    return std::make_shared<arm::ComputedTorque>(r);
  };
  const auto lpv = [&](auto r) {
    return std::make_shared<arm::LpvController>(r, design);
  };
  const double mf = ctx.params.GetDouble("robust.forearm_mass_factor");
  const double ff = ctx.params.GetDouble("robust.friction_factor");
  const ModelPtr heavy = arm::PerturbedArm(model.get(), mf, 1.0);
  const ModelPtr rough = arm::PerturbedArm(model.get(), 1.0, ff);
  const std::string hn = " forearm x" + FormatReadable(mf, 3);
  const std::string fn = " friction x" + FormatReadable(ff, 3);
  std::vector<arm_lpv::TrackingRow> rows = {
      {"PD", arm::RunSeedMotion(model, pd)},
      {"CT", arm::RunSeedMotion(model, ct)},
      {"LPV", arm::RunSeedMotion(model, lpv)},
      {"PD" + hn, arm::RunSeedMotion(heavy, pd)},
      {"LPV" + hn, arm::RunSeedMotion(heavy, lpv)},
      {"PD" + fn, arm::RunSeedMotion(rough, pd)},
      {"LPV" + fn, arm::RunSeedMotion(rough, lpv)}};
  arm_lpv::ReportTracking(rows, *design, ctx.folder, ctx.metrics);
  std::vector<arm::MotionRecord> runs;
  for (const auto& r : rows) runs.push_back(r.run);
  arm_lpv::CheckDesign(
      *design, static_cast<int>(ctx.params.GetInt("check.grid_per_axis")), runs,
      ctx.folder, ctx.metrics);
  ctx.folder.Log("arm_lpv: gamma " + FormatReadable(design->gamma, 4) +
                 ", combined RMSE PD " +
                 FormatReadable(rows[0].run.rmse.Combined(3) * 180 / M_PI, 4) +
                 " deg, LPV " +
                 FormatReadable(rows[2].run.rmse.Combined(3) * 180 / M_PI, 4) +
                 " deg");
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  const pg::ExperimentSpec spec{
      "arm_lpv",
      "Seed 004's gain-scheduled LPV controller of the arm: quasi-LPV model "
      "identified from MuJoCo, PCA parameter-set mapping, polytopic mixed "
      "S/KS LMIs solved with SDPA, checks of the design and the seed's RMSE "
      "table against the manufacturer's PD (docs/LPV.md).",
      1.2, pg::Declare, /*declares_shared_blocks=*/true};
  return pg::RunExperiment(argc, argv, spec, pg::Run);
}
