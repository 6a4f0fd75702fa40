#include "scenarios/params.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace robosim::scenarios {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string joined(const std::vector<double>& v) {
  std::ostringstream os;
  for (size_t i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
  return os.str();
}

// Parses one finite number; the whole token must be consumed.
bool parseNumber(const std::string& token, double& out) {
  const std::string t = trim(token);
  if (t.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end && *end == '\0' && errno != ERANGE;
}

}  // namespace

ParamSpec ParamSpec::number(std::string key, double def, std::string unit, std::string meaning) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = Kind::kNumber;
  s.number_default = {def};
  s.unit = std::move(unit);
  s.meaning = std::move(meaning);
  return s;
}

ParamSpec ParamSpec::vector(std::string key, std::vector<double> def, std::string unit, std::string meaning) {
  ParamSpec s = number(std::move(key), 0, std::move(unit), std::move(meaning));
  s.kind = Kind::kVector;
  s.number_default = std::move(def);
  return s;
}

ParamSpec ParamSpec::choice(std::string key, std::string def, std::vector<std::string> choices, std::string meaning) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = Kind::kChoice;
  s.text_default = std::move(def);
  s.choices = std::move(choices);
  s.meaning = std::move(meaning);
  return s;
}

ParamSpec ParamSpec::text(std::string key, std::string def, std::string meaning) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = Kind::kText;
  s.text_default = std::move(def);
  s.meaning = std::move(meaning);
  return s;
}

ParamSet::ParamSet(std::vector<ParamSpec> specs) : specs_(std::move(specs)) {
  for (const auto& s : specs_) {
    if (s.kind == ParamSpec::Kind::kNumber || s.kind == ParamSpec::Kind::kVector) {
      numbers_[s.key] = s.number_default;
    } else {
      texts_[s.key] = s.text_default;
    }
  }
}

std::string ParamSet::validKeys() const {
  std::string keys;
  for (const auto& s : specs_) keys += (keys.empty() ? "" : ", ") + s.key;
  return keys;
}

const ParamSpec& ParamSet::spec(const std::string& key) const {
  for (const auto& s : specs_) {
    if (s.key == key) return s;
  }
  throw ParamError("unknown parameter '" + key + "'; valid keys: " + validKeys());
}

void ParamSet::set(const std::string& key, const std::string& value, const std::string& origin) {
  const ParamSpec& s = spec(key);
  const std::string where = " (from " + origin + ")";
  switch (s.kind) {
    case ParamSpec::Kind::kChoice: {
      const std::string v = trim(value);
      for (const auto& c : s.choices) {
        if (c == v) {
          texts_[key] = v;
          set_keys_[key] = true;
          return;
        }
      }
      std::string list;
      for (const auto& c : s.choices) list += (list.empty() ? "" : ", ") + c;
      throw ParamError("parameter '" + key + "': '" + v + "' is not one of " + list + where);
    }
    case ParamSpec::Kind::kText:
      if (trim(value).empty()) throw ParamError("parameter '" + key + "' must not be empty" + where);
      texts_[key] = trim(value);
      set_keys_[key] = true;
      return;
    case ParamSpec::Kind::kNumber:
    case ParamSpec::Kind::kVector: {
      std::vector<double> parsed;
      std::stringstream ss(value);
      std::string token;
      while (std::getline(ss, token, ',')) {
        double x;
        if (!parseNumber(token, x)) {
          throw ParamError("parameter '" + key + "': '" + trim(token) + "' is not a number" + where);
        }
        if (!std::isfinite(x)) throw ParamError("parameter '" + key + "': value must be finite, got " + trim(token) + where);
        parsed.push_back(x);
      }
      if (!value.empty() && value.back() == ',') {
        throw ParamError("parameter '" + key + "': trailing comma in '" + value + "'" + where);
      }
      const size_t want = s.number_default.size();
      if (parsed.size() != want) {
        throw ParamError("parameter '" + key + "' needs " + std::to_string(want) + (want == 1 ? " number" : " numbers") +
                         " (e.g. " + joined(s.number_default) + "), got " + std::to_string(parsed.size()) + ": '" +
                         value + "'" + where);
      }
      for (double x : parsed) {
        if (x < s.min || (s.min_exclusive && x == s.min)) {
          std::ostringstream os;
          os << "parameter '" << key << "' must be " << (s.min_exclusive ? "> " : ">= ") << s.min << ", got " << x
             << where;
          throw ParamError(os.str());
        }
      }
      numbers_[key] = parsed;
      set_keys_[key] = true;
      return;
    }
  }
}

void ParamSet::setAssignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ParamError("--set expects KEY=VALUE, got '" + assignment + "'; valid keys: " + validKeys());
  }
  set(trim(assignment.substr(0, eq)), assignment.substr(eq + 1), "--set");
}

void ParamSet::loadYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParamError("cannot read config file '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw ParamError("config file '" + path + "' is not valid YAML: " + e.what());
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw ParamError("config file '" + path + "' must be a mapping of KEY: VALUE");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    std::string text;
    if (v.IsSequence()) {
      for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].IsScalar()) throw ParamError("config '" + path + "': '" + key + "' must be a list of numbers");
        text += (i ? "," : "") + v[i].as<std::string>();
      }
    } else if (v.IsScalar()) {
      text = v.as<std::string>();
    } else {
      throw ParamError("config '" + path + "': '" + key + "' must be a scalar or a list");
    }
    set(key, text, path);
  }
}

double ParamSet::number(const std::string& key) const {
  const ParamSpec& s = spec(key);
  if (s.kind != ParamSpec::Kind::kNumber) throw std::logic_error("parameter '" + key + "' is not a number");
  return numbers_.at(key)[0];
}

Eigen::VectorXd ParamSet::vector(const std::string& key) const {
  const ParamSpec& s = spec(key);
  if (s.kind != ParamSpec::Kind::kVector && s.kind != ParamSpec::Kind::kNumber) {
    throw std::logic_error("parameter '" + key + "' is not numeric");
  }
  const auto& v = numbers_.at(key);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

const std::string& ParamSet::text(const std::string& key) const {
  const ParamSpec& s = spec(key);
  if (s.kind != ParamSpec::Kind::kChoice && s.kind != ParamSpec::Kind::kText) {
    throw std::logic_error("parameter '" + key + "' is not text");
  }
  return texts_.at(key);
}

nlohmann::json ParamSet::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& s : specs_) {
    switch (s.kind) {
      case ParamSpec::Kind::kNumber: j[s.key] = numbers_.at(s.key)[0]; break;
      case ParamSpec::Kind::kVector: j[s.key] = numbers_.at(s.key); break;
      default: j[s.key] = texts_.at(s.key); break;
    }
  }
  return j;
}

void ParamSet::print(std::ostream& os) const {
  os << std::left << std::setw(18) << "key" << std::setw(26) << "default" << std::setw(12) << "unit"
     << "meaning\n";
  for (const auto& s : specs_) {
    std::string def;
    if (s.kind == ParamSpec::Kind::kNumber || s.kind == ParamSpec::Kind::kVector) {
      def = joined(s.number_default);
    } else {
      def = s.text_default;
    }
    std::string meaning = s.meaning;
    if (s.kind == ParamSpec::Kind::kChoice) {
      std::string list;
      for (const auto& c : s.choices) list += (list.empty() ? "" : "|") + c;
      meaning += " (" + list + ")";
    }
    os << std::left << std::setw(18) << s.key << std::setw(26) << def << std::setw(12) << (s.unit.empty() ? "-" : s.unit)
       << meaning << "\n";
  }
}

}  // namespace robosim::scenarios
