#include "src/sweep/spec.h"

#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "src/io/toml_file.h"
#include "src/sim/error.h"

namespace pg::sweep {
namespace {

// Errors name the spec file and the key.
struct Reader {
  std::string path;
  [[noreturn]] void Fail(const std::string& key,
                         const std::string& what) const {
    throw Error("sweep spec '" + path + "': '" + key + "': " + what);
  }
  void OnlyKeys(const toml::table& t, const std::string& where,
                const std::set<std::string>& allowed) const {
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(where + key, "unknown key (allowed here: " + list + ")");
      }
    }
  }
  double Number(const toml::node* n, const std::string& key) const {
    if (!n) Fail(key, "missing");
    if (auto i = n->value_exact<std::int64_t>()) return static_cast<double>(*i);
    if (auto d = n->value_exact<double>()) {
      if (!std::isfinite(*d)) Fail(key, "not a finite number");
      return *d;
    }
    Fail(key, "not a number");
  }
};

// --set text of one TOML value (numbers, booleans, strings, number lists)
std::string ValueText(const toml::node& n, const Reader& r,
                      const std::string& key) {
  if (auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  if (auto i = n.value_exact<std::int64_t>()) return std::to_string(*i);
  if (n.value_exact<double>()) return NumberText(r.Number(&n, key));
  if (auto s = n.value_exact<std::string>()) return *s;
  if (const auto* arr = n.as_array()) {
    std::string t = "[";
    for (size_t k = 0; k < arr->size(); ++k) {
      t += (k ? ", " : "") + NumberText(r.Number(arr->get(k), key));
    }
    return t + "]";
  }
  r.Fail(key, "unsupported value (number, boolean, string or number list)");
}

void Flatten(const toml::table& t, const std::string& prefix, const Reader& r,
             std::vector<std::pair<std::string, std::string>>* out) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      Flatten(*sub, key + ".", r, out);
    } else {
      out->emplace_back(key, ValueText(node, r, "fixed." + key));
    }
  }
}

Axis ReadAxis(const toml::table& t, const Reader& r, int index) {
  const std::string where = "axis[" + std::to_string(index) + "].";
  r.OnlyKeys(t, where, {"key", "values", "range", "linspace", "uniform"});
  Axis a;
  const auto key = t["key"].value<std::string>();
  if (!key || key->empty()) r.Fail(where + "key", "missing or empty");
  a.key = *key;
  const std::string at = "axis '" + a.key + "'";
  const int forms = t.contains("values") + t.contains("range") +
                    t.contains("linspace") + t.contains("uniform");
  if (forms != 1) {
    r.Fail(at, "give exactly one of values, range, linspace, uniform");
  }
  if (const auto* list = t["values"].as_array()) {
    for (const auto& v : *list) a.values.push_back(ValueText(v, r, at));
    if (a.values.empty()) r.Fail(at, "empty axis (values = [])");
  } else if (const auto* range = t["range"].as_table()) {
    r.OnlyKeys(*range, at + ".range.", {"from", "to", "step"});
    const double from = r.Number(range->get("from"), at + ".range.from");
    const double to = r.Number(range->get("to"), at + ".range.to");
    const double step = r.Number(range->get("step"), at + ".range.step");
    if (!(step > 0.0)) r.Fail(at, "range step must be > 0");
    if (to < from) r.Fail(at, "empty range (to < from)");
    const double n = std::floor((to - from) / step * (1 + 1e-12) + 1e-9);
    if (n > 1e5) r.Fail(at, "range has more than 100000 values");
    for (int k = 0; k <= static_cast<int>(n); ++k) {
      a.values.push_back(NumberText(from + k * step));
    }
  } else if (const auto* lin = t["linspace"].as_table()) {
    r.OnlyKeys(*lin, at + ".linspace.", {"from", "to", "n"});
    const double from = r.Number(lin->get("from"), at + ".linspace.from");
    const double to = r.Number(lin->get("to"), at + ".linspace.to");
    const auto n = lin->get("n") ? lin->get("n")->value_exact<std::int64_t>()
                                 : std::nullopt;
    if (!n || *n < 1 || *n > 100000) r.Fail(at, "linspace n must be 1..100000");
    for (int k = 0; k < *n; ++k) {
      const double u = *n == 1 ? 0.0 : static_cast<double>(k) / (*n - 1);
      a.values.push_back(NumberText(k + 1 == *n ? to : from + u * (to - from)));
    }
  } else if (const auto* uni = t["uniform"].as_table()) {
    r.OnlyKeys(*uni, at + ".uniform.", {"min", "max"});
    a.continuous = true;
    a.lo = r.Number(uni->get("min"), at + ".uniform.min");
    a.hi = r.Number(uni->get("max"), at + ".uniform.max");
    if (!(a.hi > a.lo)) r.Fail(at, "empty interval (max <= min)");
  } else {
    r.Fail(at, "values must be a list, range/linspace/uniform a table");
  }
  return a;
}

void ReadSampling(const toml::table& t, const Reader& r, Spec* s) {
  r.OnlyKeys(t, "sampling.", {"method", "points", "seed"});
  const std::string method = t["method"].value_or(std::string("grid"));
  if (method == "grid") {
    s->sampling = Sampling::kGrid;
  } else if (method == "random") {
    s->sampling = Sampling::kRandom;
  } else if (method == "lhs") {
    s->sampling = Sampling::kLatinHypercube;
  } else {
    r.Fail("sampling.method", "'" + method + "' is not grid, random or lhs");
  }
  const auto points = t["points"].value_exact<std::int64_t>();
  if (s->sampling != Sampling::kGrid) {
    if (!points || *points < 1 || *points > 1000000) {
      r.Fail("sampling.points", "random and lhs need points = 1..1000000");
    }
    s->samples = static_cast<int>(*points);
  } else if (points) {
    r.Fail("sampling.points", "a grid takes every combination; no points");
  }
  const auto seed = t["seed"].value_exact<std::int64_t>();
  if (t.contains("seed") && (!seed || *seed < 0)) {
    r.Fail("sampling.seed", "must be an integer >= 0");
  }
  if (seed) s->sampling_seed = static_cast<std::uint64_t>(*seed);
}

void ReadOptimise(const toml::table& t, const Reader& r, Spec* s) {
  r.OnlyKeys(t, "optimise.",
             {"method", "metric", "goal", "population", "iterations", "seed"});
  OptimiseSpec& o = s->optimise;
  o.enabled = true;
  o.method = t["method"].value_or(std::string("pso"));
  if (o.method != "pso" && o.method != "ga") {
    r.Fail("optimise.method", "'" + o.method + "' is not pso or ga");
  }
  o.metric = t["metric"].value_or(std::string());
  if (o.metric.empty()) r.Fail("optimise.metric", "missing (a metric name)");
  const std::string goal = t["goal"].value_or(std::string("minimise"));
  if (goal != "minimise" && goal != "maximise") {
    r.Fail("optimise.goal", "'" + goal + "' is not minimise or maximise");
  }
  o.maximise = goal == "maximise";
  auto count = [&](const char* key, int lo, int hi, int fallback) {
    if (!t.contains(key)) return fallback;
    const auto v = t[key].value_exact<std::int64_t>();
    if (!v || *v < lo || *v > hi) {
      r.Fail(std::string("optimise.") + key, "must be an integer " +
                                                 std::to_string(lo) + ".." +
                                                 std::to_string(hi));
    }
    return static_cast<int>(*v);
  };
  o.population = count("population", 2, 100000, o.population);
  o.iterations = count("iterations", 1, 100000, o.iterations);
  o.seed = static_cast<std::uint64_t>(count("seed", 0, 2147483647, 1));
  if (s->axes.empty()) r.Fail("optimise", "needs at least one [[axis]]");
  for (const auto& a : s->axes) {
    if (!a.continuous) {
      r.Fail(a.key,
             "an optimised axis must be a uniform = {min, max} interval");
    }
  }
}

void ReadSeeds(const toml::table& root, const Reader& r, Spec* s) {
  if (root.contains("seeds") && root.contains("replicates")) {
    r.Fail("seeds", "give seeds or replicates, not both");
  }
  if (const auto* list = root["seeds"].as_array()) {
    s->seeds.clear();
    for (const auto& v : *list) {
      const auto seed = v.value_exact<std::int64_t>();
      if (!seed || *seed < 0) r.Fail("seeds", "every seed an integer >= 0");
      s->seeds.push_back(*seed);
    }
    if (s->seeds.empty()) r.Fail("seeds", "empty list");
  } else if (root.contains("seeds")) {
    r.Fail("seeds", "must be a list of integers");
  }
  if (root.contains("replicates")) {
    const auto n = root["replicates"].value_exact<std::int64_t>();
    if (!n || *n < 1 || *n > 100000) r.Fail("replicates", "must be 1..100000");
    s->seeds.clear();
    for (std::int64_t k = 1; k <= *n; ++k) s->seeds.push_back(k);
  }
}

}  // namespace

std::string NumberText(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  std::string t(buf, res.ptr);
  if (t == "-0") t = "0";
  return t;
}

Spec LoadSpec(const std::string& path) {
  const toml::table root = ParseTomlFile(path, "sweep spec");
  const Reader r{path};
  r.OnlyKeys(root, "",
             {"experiment", "seeds", "replicates", "video", "run_time_limit_s",
              "fixed", "axis", "sampling", "optimise", "plot_metrics"});
  Spec s;
  s.path = path;
  const auto exp = root["experiment"].value<std::string>();
  if (!exp || exp->empty()) r.Fail("experiment", "missing");
  s.experiment = *exp;
  ReadSeeds(root, r, &s);
  if (root.contains("video")) {
    const auto v = root["video"].value_exact<bool>();
    if (!v) r.Fail("video", "must be true or false");
    s.video = *v;
  }
  if (root.contains("run_time_limit_s")) {
    s.run_time_limit_s =
        r.Number(root.get("run_time_limit_s"), "run_time_limit_s");
    if (!(s.run_time_limit_s > 0)) r.Fail("run_time_limit_s", "must be > 0");
  }
  if (const auto* fixed = root["fixed"].as_table()) {
    Flatten(*fixed, "", r, &s.fixed);
  }
  if (const auto* axes = root["axis"].as_array()) {
    for (size_t k = 0; k < axes->size(); ++k) {
      const auto* t = axes->get(k)->as_table();
      if (!t) r.Fail("axis", "use [[axis]] tables");
      s.axes.push_back(ReadAxis(*t, r, static_cast<int>(k)));
    }
  }
  std::set<std::string> seen;
  for (const auto& a : s.axes) {
    if (!seen.insert(a.key).second) r.Fail(a.key, "swept twice");
    for (const auto& f : s.fixed) {
      if (f.first == a.key) r.Fail(a.key, "both fixed and swept");
    }
    if (a.key == "run.seed") r.Fail(a.key, "seeds are swept by seeds = [...]");
  }
  if (root.contains("sampling") && root.contains("optimise")) {
    r.Fail("optimise", "give [sampling] or [optimise], not both");
  }
  if (const auto* sampling = root["sampling"].as_table()) {
    ReadSampling(*sampling, r, &s);
  }
  if (const auto* optimise = root["optimise"].as_table()) {
    ReadOptimise(*optimise, r, &s);
  } else if (root.contains("optimise")) {
    r.Fail("optimise", "must be a table ([optimise])");
  }
  for (const auto& a : s.axes) {
    if (a.continuous && s.sampling == Sampling::kGrid && !s.optimise.enabled) {
      r.Fail(a.key, "a uniform interval needs sampling.method random or lhs");
    }
  }
  if (const auto* pm = root["plot_metrics"].as_array()) {
    for (const auto& v : *pm) {
      const auto m = v.value<std::string>();
      if (!m) r.Fail("plot_metrics", "a list of metric names");
      s.plot_metrics.push_back(*m);
    }
  }
  return s;
}

}  // namespace pg::sweep
