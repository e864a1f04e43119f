// What a ping-pong run writes: CSV logs of the camera frames (ball truth,
// detections, continuous predictions) and of the arm (references, joints,
// paddle), a per-throw summary, metrics.json figures, and the plots.
// Units: m, s, rad, px; the frames' world columns and the ball are world
// frame.
#ifndef PG_EXPERIMENTS_PINGPONG_REPORT_H_
#define PG_EXPERIMENTS_PINGPONG_REPORT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/pingpong/rally.h"

namespace pg {

// Error of a planning prediction against the true crossing: position (m)
// and time (s); NaN where either is missing.
struct PredictionError {
  double position = NAN;
  double time = NAN;
};
PredictionError ErrorOf(const ThrowResult& r, const BallPrediction& p);

// frames.csv and arm.csv, streamed as the throws run: the columns (units
// in the names; times are step count * timestep) and one row of a record
std::vector<std::string> FrameColumns();
void FrameRow(int throw_index, const FrameRecord& f, std::vector<double>& row);
std::vector<std::string> ArmColumns();
void ArmRow(int throw_index, const ArmRecord& a, std::vector<double>& row);

// throws.csv: one row per throw
void WriteThrowsCsv(const std::string& path,
                    const std::vector<ThrowResult>& rs);

// Figures of the run into `metrics` (hit rate, prediction errors at t1/t2
// for both estimators, detection rate, joint RMSE per joint and the seed's
// table, paddle-ball distances, where hit balls went).
void SummarizeThrows(const std::vector<ThrowResult>& rs,
                     const std::string& design, nlohmann::json& metrics);

// The predictions (flight plane, hit height over time) and the joint
// tracking of throw `r`, as two PNG files.
void SavePingpongPlots(const ThrowResult& r, const std::string& predictions_png,
                       const std::string& joints_png);

}  // namespace pg

#endif  // PG_EXPERIMENTS_PINGPONG_REPORT_H_
