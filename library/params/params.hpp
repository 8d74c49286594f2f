#pragma once
// Validated parameter values of one component (or section), converted to SI, with defaults filled in.
// Builders read these; they never see the raw tree, so they need no error handling of their own for
// anything the spec could express.
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "core/location.hpp"
#include "core/vec.hpp"
#include "expr/time_function.hpp"

namespace dpm {

class Params;
using ParamsList = std::vector<Params>;

class Params {
 public:
  using Value = std::variant<double, long long, bool, std::string, Vec3, TimeFunction, TimeVector,
                             std::vector<std::string>, ParamsList, std::vector<double>, std::vector<Vec3>>;

  std::string type;       // the component type, for components
  SourceLocation where;   // the map this came from

  void set(const std::string& key, Value v, SourceLocation at) {
    values_[key] = std::move(v);
    where_[key] = std::move(at);
  }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  SourceLocation whereOf(const std::string& key) const;  // falls back to the map's location

  double real(const std::string& key) const { return get<double>(key); }
  long long integer(const std::string& key) const { return get<long long>(key); }
  bool boolean(const std::string& key) const { return get<bool>(key); }
  const std::string& string(const std::string& key) const { return get<std::string>(key); }
  const Vec3& vector(const std::string& key) const { return get<Vec3>(key); }
  const TimeFunction& function(const std::string& key) const { return get<TimeFunction>(key); }
  const TimeVector& vectorFunction(const std::string& key) const { return get<TimeVector>(key); }
  const std::vector<std::string>& strings(const std::string& key) const {
    return get<std::vector<std::string>>(key);
  }
  const ParamsList& list(const std::string& key) const { return get<ParamsList>(key); }
  const std::vector<double>& reals(const std::string& key) const { return get<std::vector<double>>(key); }
  const std::vector<Vec3>& vectors(const std::string& key) const { return get<std::vector<Vec3>>(key); }
  const Params& section(const std::string& key) const { return list(key).at(0); }

 private:
  template <class T>
  const T& get(const std::string& key) const;
  std::map<std::string, Value> values_;
  std::map<std::string, SourceLocation> where_;
};

}  // namespace dpm
