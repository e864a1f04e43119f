// arm_lpv's parts: the PCA and LMI study over the number of components,
// the checks of the chosen design, and the tracking comparison.
#ifndef PG_EXPERIMENTS_ARM_LPV_STUDY_H_
#define PG_EXPERIMENTS_ARM_LPV_STUDY_H_

#include <nlohmann/json.hpp>

#include "controllers/arm/lpv_eval.h"
#include "controllers/arm/lpv_synthesis.h"
#include "src/io/run_folder.h"

namespace pg::arm_lpv {

// PCA accuracy, model error and one synthesis per number of components
// 1..4 (singular_values.csv, lmi_report.md); metrics["pca"], ["lmi"]
void StudyComponents(const arm::LpvArmConstants& b,
                     const arm::LpvDesignOptions& o, RunFolder& folder,
                     nlohmann::json& metrics);

// frozen grid, recorded trajectory and L2 gain checks of d
// (plots/singular_values.png); metrics["checks"]
void CheckDesign(const arm::LpvDesign& d, int grid_per_axis,
                 const std::vector<arm::MotionRecord>& runs, RunFolder& folder,
                 nlohmann::json& metrics);

struct TrackingRow {
  std::string name;
  arm::MotionRecord run;
};
// the seed's table with ours beside it (tracking.md, tracking.csv, plots)
void ReportTracking(const std::vector<TrackingRow>& rows,
                    const arm::LpvDesign& d, RunFolder& folder,
                    nlohmann::json& metrics);

}  // namespace pg::arm_lpv

#endif  // PG_EXPERIMENTS_ARM_LPV_STUDY_H_
