// Outputs of cf_attitude_analysis: metrics.json entries for every number of
// the chain and the flight, attitude_chain.md, the Bode and step CSVs and
// the plots (seed figures 8, 10, 11 and the real-plant overlay).
#ifndef PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_REPORT_H_
#define PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_REPORT_H_

#include <nlohmann/json.hpp>

#include "experiments/cf_attitude_analysis/analysis.h"
#include "experiments/cf_attitude_analysis/flight.h"
#include "src/io/run_folder.h"

namespace pg::att {

// Every number of the chain, the plant-informed model and the step metrics
// of all models (deterministic; no timings).
nlohmann::json AnalysisMetrics(const Analysis& a);
nlohmann::json FlightMetrics(const FlightSetup& s, const FlightResult& f);

// bode.csv and step_models.csv (one column per model); the flight writes
// step_comparison.csv as it flies (flight.h).
void WriteAnalysisCsvs(const Analysis& a, RunFolder& folder);

// plots/*.png
void WritePlots(const Analysis& a, const FlightSetup& s, const FlightResult& f,
                RunFolder& folder);

// attitude_chain.md: the seed table, then the real plant against the models.
void WriteReport(const Analysis& a, const FlightSetup& s, const FlightResult& f,
                 RunFolder& folder, nlohmann::json& metrics);

}  // namespace pg::att

#endif  // PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_REPORT_H_
