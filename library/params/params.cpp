#include "params/params.hpp"

#include <stdexcept>

namespace dpm {

SourceLocation Params::whereOf(const std::string& key) const {
  const auto it = where_.find(key);
  return it == where_.end() ? where : it->second;
}

template <class T>
const T& Params::get(const std::string& key) const {
  const auto it = values_.find(key);
  // Reaching either branch is a bug in a builder (asking for a key its spec does not declare), not a user error.
  if (it == values_.end()) throw std::logic_error("parameter '" + key + "' was not set in '" + type + "'");
  if (const T* v = std::get_if<T>(&it->second)) return *v;
  throw std::logic_error("parameter '" + key + "' of '" + type + "' has another type");
}

template const double& Params::get<double>(const std::string&) const;
template const long long& Params::get<long long>(const std::string&) const;
template const bool& Params::get<bool>(const std::string&) const;
template const std::string& Params::get<std::string>(const std::string&) const;
template const Vec3& Params::get<Vec3>(const std::string&) const;
template const TimeFunction& Params::get<TimeFunction>(const std::string&) const;
template const TimeVector& Params::get<TimeVector>(const std::string&) const;
template const std::vector<std::string>& Params::get<std::vector<std::string>>(const std::string&) const;
template const ParamsList& Params::get<ParamsList>(const std::string&) const;
template const std::vector<double>& Params::get<std::vector<double>>(const std::string&) const;
template const std::vector<Vec3>& Params::get<std::vector<Vec3>>(const std::string&) const;

}  // namespace dpm
