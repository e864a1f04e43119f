// Parameters declared once: each parameter is one line binding a key, its
// bounds, unit and help text to one field of a plain struct. The default is
// the field's value in the struct handed to Declare (normally the struct's
// own default member initialisers), so a default is written exactly once.
//
//   struct Stand { double timestep_s = 0.00025; int levels = 12; };
//   ParamBinding<Stand> StandParams() {
//     ParamBinding<Stand> b;
//     b.Bind("stand.timestep_s", &Stand::timestep_s, "s", {1e-5, 1e-3},
//            "physics step of the stand");
//     b.Bind("stand.levels", &Stand::levels, "", {1, 100}, "PWM levels");
//     return b;
//   }
//   StandParams().Declare(params);                   // defaults from Stand{}
//   const Stand s = StandParams().Read(params);       // after parsing
//
// A dimensional key ends with its unit: unit "m/s" needs "_m_s", "kg m^2"
// "_kg_m2", "N" "_n" (UnitSuffix); an empty unit marks a dimensionless
// number, a count or a switch. Shared blocks (src/io/shared_params.h and
// the blocks of controllers/) are bindings of their own structs, included
// into an experiment's binding on a member with Include. Renamed declares an
// old spelling that is rejected with a message naming the new key.
#ifndef PG_IO_PARAM_BINDING_H_
#define PG_IO_PARAM_BINDING_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "src/io/params.h"

namespace pg {

// closed interval of valid values (ints are checked as integers)
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

// "m/s" -> "m_s", "kg m^2" -> "kg_m2", "N" -> "n", "Hz" -> "hz": the key
// suffix a unit asks for (lower case, '/' and ' ' to '_', '^' dropped).
std::string UnitSuffix(const std::string& unit);

// Throws pg::Error unless `key` ends with "_" + UnitSuffix(unit) (any key
// for an empty unit).
void CheckUnitSuffix(const std::string& key, const std::string& unit);

// "help [unit]" as shown by --help
std::string HelpWithUnit(const std::string& help, const std::string& unit);

namespace binding_detail {
void DeclareInt(ParamSet& p, const std::string& key, std::int64_t def,
                const std::string& help, Bounds b);
}  // namespace binding_detail

template <class S>
class ParamBinding {
 public:
  // a number
  ParamBinding& Bind(const std::string& key, double S::*field,
                     const std::string& unit, Bounds bounds,
                     const std::string& help) {
    CheckUnitSuffix(key, unit);
    const std::string h = HelpWithUnit(help, unit);
    return Add(
        key,
        [=](ParamSet& p, const S& d) {
          p.AddDouble(key, d.*field, h, bounds.lo, bounds.hi);
        },
        [=](const ParamSet& p, S& s) { s.*field = p.GetDouble(key); });
  }
  // an integer (int, long, std::int64_t fields)
  template <class I>
  requires(std::is_integral_v<I> && !std::is_same_v<I, bool>)
      ParamBinding& Bind(const std::string& key, I S::*field,
                         const std::string& unit, Bounds bounds,
                         const std::string& help) {
    CheckUnitSuffix(key, unit);
    const std::string h = HelpWithUnit(help, unit);
    return Add(
        key,
        [=](ParamSet& p, const S& d) {
          binding_detail::DeclareInt(p, key, d.*field, h, bounds);
        },
        [=](const ParamSet& p, S& s) {
          s.*field = static_cast<I>(p.GetInt(key));
        });
  }
  // an integer restricted to `choices`
  template <class I>
  requires(std::is_integral_v<I> && !std::is_same_v<I, bool>)
      ParamBinding& Bind(const std::string& key, I S::*field,
                         const std::vector<std::int64_t>& choices,
                         const std::string& help) {
    return Add(
        key,
        [=](ParamSet& p, const S& d) {
          p.AddIntChoice(key, d.*field, choices, help);
        },
        [=](const ParamSet& p, S& s) {
          s.*field = static_cast<I>(p.GetInt(key));
        });
  }
  // a switch
  ParamBinding& Bind(const std::string& key, bool S::*field,
                     const std::string& help) {
    return Add(
        key, [=](ParamSet& p, const S& d) { p.AddBool(key, d.*field, help); },
        [=](const ParamSet& p, S& s) { s.*field = p.GetBool(key); });
  }
  // a string restricted to `choices` (free text when empty)
  ParamBinding& Bind(const std::string& key, std::string S::*field,
                     const std::vector<std::string>& choices,
                     const std::string& help) {
    return Add(
        key,
        [=](ParamSet& p, const S& d) {
          if (choices.empty()) {
            p.AddString(key, d.*field, help);
          } else {
            p.AddChoice(key, d.*field, choices, help);
          }
        },
        [=](const ParamSet& p, S& s) { s.*field = p.GetString(key); });
  }
  // a fixed-length vector of numbers (the default's length)
  template <std::size_t N>
  ParamBinding& Bind(const std::string& key, std::array<double, N> S::*field,
                     const std::string& unit, const std::string& help) {
    CheckUnitSuffix(key, unit);
    const std::string h = HelpWithUnit(help, unit);
    return Add(
        key,
        [=](ParamSet& p, const S& d) {
          const auto& a = d.*field;
          p.AddVector(key, std::vector<double>(a.begin(), a.end()), h);
        },
        [=](const ParamSet& p, S& s) {
          const std::vector<double>& v = p.GetVector(key);
          for (std::size_t i = 0; i < N; ++i) (s.*field)[i] = v[i];
        });
  }
  ParamBinding& Bind(const std::string& key, std::vector<double> S::*field,
                     const std::string& unit, const std::string& help) {
    CheckUnitSuffix(key, unit);
    const std::string h = HelpWithUnit(help, unit);
    return Add(
        key, [=](ParamSet& p, const S& d) { p.AddVector(key, d.*field, h); },
        [=](const ParamSet& p, S& s) { s.*field = p.GetVector(key); });
  }

  // a fixed-length vector held in another form (e.g. an Eigen vector):
  // `get(s)` gives it as numbers, `set(s, v)` stores them
  ParamBinding& BindVector(
      const std::string& key, const std::string& unit, const std::string& help,
      std::function<std::vector<double>(const S&)> get,
      std::function<void(S&, const std::vector<double>&)> set) {
    CheckUnitSuffix(key, unit);
    const std::string h = HelpWithUnit(help, unit);
    return Add(
        key, [=](ParamSet& p, const S& d) { p.AddVector(key, get(d), h); },
        [=](const ParamSet& p, S& s) { set(s, p.GetVector(key)); });
  }

  // a choice held in another form (an enum, or more than one field):
  // `get(s)` names it (one of `choices`), `set(s, name)` stores it
  ParamBinding& BindChoice(const std::string& key,
                           const std::vector<std::string>& choices,
                           const std::string& help,
                           std::function<std::string(const S&)> get,
                           std::function<void(S&, const std::string&)> set) {
    return Add(
        key,
        [=](ParamSet& p, const S& d) {
          p.AddChoice(key, get(d), choices, help);
        },
        [=](const ParamSet& p, S& s) { set(s, p.GetString(key)); });
  }

  // Every parameter of `block` (a shared block) on member `member`; the
  // defaults are those of `member` in the defaults handed to Declare.
  template <class M>
  ParamBinding& Include(M S::*member, const ParamBinding<M>& block) {
    for (const auto& e : block.entries_) {
      Add(
          e.key,
          [=, declare = e.declare](ParamSet& p, const S& d) {
            declare(p, d.*member);
          },
          [=, read = e.read](const ParamSet& p, S& s) { read(p, s.*member); });
    }
    for (const auto& r : block.renamed_) renamed_.push_back(r);
    return *this;
  }

  // Every parameter of `block`, a binding of a base class of S (a library's
  // configuration that S extends); defaults from that part of S.
  template <class B>
  requires(std::is_base_of_v<B, S> && !std::is_same_v<B, S>)
      ParamBinding& IncludeBase(const ParamBinding<B>& block) {
    for (const auto& e : block.entries_) {
      Add(
          e.key,
          [declare = e.declare](ParamSet& p, const S& d) {
            declare(p, static_cast<const B&>(d));
          },
          [read = e.read](const ParamSet& p, S& s) {
            read(p, static_cast<B&>(s));
          });
    }
    for (const auto& r : block.renamed_) renamed_.push_back(r);
    return *this;
  }

  // The parameters of this binding whose keys are in `keys` (an experiment
  // that uses part of a shared block offers only that part). Throws
  // pg::Error for a key the binding does not have.
  ParamBinding Only(const std::vector<std::string>& keys) const;

  // `old_key` is no longer accepted; using it names `new_key`.
  ParamBinding& Renamed(const std::string& old_key,
                        const std::string& new_key) {
    renamed_.emplace_back(old_key, new_key);
    return *this;
  }

  // Declares every parameter with its default from `defaults`, and the
  // renamed keys.
  void Declare(ParamSet& p, const S& defaults = S{}) const {
    for (const auto& e : entries_) e.declare(p, defaults);
    for (const auto& [old_key, new_key] : renamed_) {
      p.AddRenamed(old_key, new_key);
    }
  }
  // `base` with every bound field read from `p`.
  S Read(const ParamSet& p, S base = S{}) const {
    for (const auto& e : entries_) e.read(p, base);
    return base;
  }

  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const auto& e : entries_) keys.push_back(e.key);
    return keys;
  }

 private:
  template <class>
  friend class ParamBinding;
  struct Entry {
    std::string key;
    std::function<void(ParamSet&, const S&)> declare;
    std::function<void(const ParamSet&, S&)> read;
  };
  ParamBinding& Add(const std::string& key,
                    std::function<void(ParamSet&, const S&)> declare,
                    std::function<void(const ParamSet&, S&)> read) {
    entries_.push_back({key, std::move(declare), std::move(read)});
    return *this;
  }

  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, std::string>> renamed_;
};

void ThrowUnknownBindingKey(const std::string& key);

template <class S>
ParamBinding<S> ParamBinding<S>::Only(
    const std::vector<std::string>& keys) const {
  ParamBinding<S> out;
  for (const std::string& k : keys) {
    bool found = false;
    for (const auto& e : entries_) {
      if (e.key == k) {
        out.entries_.push_back(e);
        found = true;
      }
    }
    if (!found) ThrowUnknownBindingKey(k);
  }
  return out;
}

}  // namespace pg

#endif  // PG_IO_PARAM_BINDING_H_
