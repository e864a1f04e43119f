// Every number seed 000 prints for the attitude chain next to ours: the
// printed value, our value, the difference and whether it agrees to half a
// unit of the seed's last printed digit.
#ifndef PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_SEED_TABLE_H_
#define PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_SEED_TABLE_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/cf_attitude_analysis/analysis.h"

namespace pg::att {

struct SeedRow {
  std::string section;
  std::string quantity;
  double seed = 0;           // as printed
  int decimals = 0;          // printed decimals; tolerance 0.5 * 10^-decimals
  double ours = 0;           // in the seed's convention (see note)
  double tolerance = 0;      // explicit tolerance for rough values (else 0)
  bool compare_abs = false;  // compare magnitudes (a sign the OCR garbled)
  std::string note;

  double Difference() const;
  double Tolerance() const;
  bool Agrees() const;
};

// The rows for `a` (its configured chain; seed_rounding changes the
// second-order design rows).
std::vector<SeedRow> SeedRows(const Analysis& a);

// attitude_chain.md: the table with a header naming the configuration.
std::string SeedTableMarkdown(const Analysis& a,
                              const std::vector<SeedRow>& rows);
nlohmann::json SeedRowsJson(const std::vector<SeedRow>& rows);

// number with `decimals` decimals ("%.*f")
std::string Fixed(double v, int decimals);

}  // namespace pg::att

#endif  // PG_EXPERIMENTS_CF_ATTITUDE_ANALYSIS_SEED_TABLE_H_
