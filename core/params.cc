#include "core/params.h"

#include <cstdio>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <iomanip>
#include <sstream>

namespace robosim::core {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// An offending input as a message echoes it: whole when short, its start and its length when long
// (a 100 KB --set value is not printed back).
std::string shown(const std::string& v) {
  constexpr size_t kMax = 80;
  if (v.size() <= kMax) return v;
  return v.substr(0, 60) + "... (" + std::to_string(v.size()) + " characters)";
}

std::string joined(const std::vector<double>& v) {
  std::ostringstream os;
  for (size_t i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
  return os.str();
}

}  // namespace

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

bool parseNumber(const std::string& token, double& out) { return numberProblem(token, out) == nullptr; }

const char* numberProblem(const std::string& token, double& out) {
  const std::string t = trim(token);
  if (t.empty()) return "is not a number";
  std::string lower;
  for (char c : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string bare = lower[0] == '+' || lower[0] == '-' ? lower.substr(1) : lower;
  const bool special = bare == "nan" || bare == "inf" || bare == "infinity";
  // Decimal notation only (no hexadecimal, no "nan(...)"); nan and inf parse, for "must be finite".
  if (!special && lower.find_first_not_of("0123456789+-.e") != std::string::npos) return "is not a number";
  errno = 0;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  if (!end || *end != '\0') return "is not a number";
  if (errno == ERANGE) {
    return std::abs(out) > 1 ? "is too large for a double (|x| > 1.8e308)"
                             : "is too small for a double (0 < |x| < 2.2e-308; write 0 for zero)";
  }
  return nullptr;
}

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

std::string specProblem(const ParamSpec& spec) {
  const std::string& k = spec.key;
  std::string shown;
  for (char c : k.substr(0, 40)) shown += std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : std::string("\\x?");
  bool name = !k.empty() && k.size() <= 64 && !std::isdigit(static_cast<unsigned char>(k[0]));
  for (char c : k) name = name && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!name) {
    return "parameter key '" + shown + "' is not a name (letters, digits and _, not starting with a digit, at most 64): " +
           "--set KEY=VALUE could not give it";
  }
  for (double v : spec.number_default) {
    if (!std::isfinite(v)) return "parameter '" + k + "' has a default that is not finite (" + shortNumber(v) + ")";
  }
  return "";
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
  // A key pasted by mistake (a whole file) is shown by its start and length, not echoed whole.
  const std::string shown = key.size() > 80 ? key.substr(0, 60) + "... (" + std::to_string(key.size()) + " characters)" : key;
  throw ParamError("unknown parameter '" + shown + "'; valid keys: " + validKeys());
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
      throw ParamError("parameter '" + key + "': '" + shown(v) + "' is not one of " + list + where);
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
        if (const char* problem = numberProblem(token, x)) {
          throw ParamError("parameter '" + key + "': '" + shown(trim(token)) + "' " + problem + where);
        }
        parsed.push_back(x);
      }
      if (!value.empty() && value.back() == ',') {
        throw ParamError("parameter '" + key + "': trailing comma in '" + shown(value) + "'" + where);
      }
      assignNumbers(s, std::move(parsed), value, where);
      return;
    }
  }
}

void ParamSet::assignNumbers(const ParamSpec& s, std::vector<double> values, const std::string& text,
                             const std::string& where) {
  const std::string& key = s.key;
  for (double x : values) {
    if (!std::isfinite(x)) {
      std::ostringstream os;
      os << "parameter '" << key << "': value must be finite, got " << x << where;
      throw ParamError(os.str());
    }
  }
  const size_t want = s.number_default.size();
  if (s.any_size ? values.empty() : values.size() != want) {
    const std::string needs = s.any_size ? std::string("at least 1 number (e.g. ") + joined(s.number_default) + ")"
                              : want == 0 ? std::string("no numbers (the model has no joint for it)")
                                          : std::to_string(want) + (want == 1 ? " number" : " numbers") + " (e.g. " +
                                                joined(s.number_default) + ")";
    throw ParamError("parameter '" + key + "' needs " + needs + ", got " + std::to_string(values.size()) + ": '" +
                     shown(text) + "'" + where);
  }
  for (double x : values) {
    if (x < s.min || (s.min_exclusive && x == s.min) || x > s.max) {
      std::ostringstream os;
      os << "parameter '" << key << "' must be " << s.rangeText() << ", got " << x << where;
      throw ParamError(os.str());
    }
  }
  numbers_[key] = std::move(values);
  set_keys_[key] = true;
}

void ParamSet::setNumbers(const std::string& key, const std::vector<double>& values, const std::string& origin) {
  const ParamSpec& s = spec(key);
  if (s.kind != ParamSpec::Kind::kNumber && s.kind != ParamSpec::Kind::kVector) {
    throw std::logic_error("parameter '" + key + "' is not numeric");
  }
  assignNumbers(s, values, joined(values), " (from " + origin + ")");
}

void ParamSet::setNumbers(const std::string& key, const Eigen::VectorXd& values, const std::string& origin) {
  setNumbers(key, std::vector<double>(values.data(), values.data() + values.size()), origin);
}

bool ParamSet::has(const std::string& key) const {
  for (const auto& s : specs_) {
    if (s.key == key) return true;
  }
  return false;
}

std::string ParamSpec::rangeText() const {
  std::ostringstream os;
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) os << (min_exclusive ? "> " : "") << min << (min_exclusive ? " and <= " : " ... ") << max;
  else if (lo) os << (min_exclusive ? "> " : ">= ") << min;
  else if (hi) os << "<= " << max;
  return os.str();
}

void ParamSet::setAssignment(const std::string& assignment, const std::string& option) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ParamError(option + " expects KEY=VALUE, got '" + assignment + "'; valid keys: " + validKeys());
  }
  set(trim(assignment.substr(0, eq)), assignment.substr(eq + 1), option);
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

const std::vector<double>& ParamSet::numbers(const std::string& key) const {
  const ParamSpec& s = spec(key);
  if (s.kind != ParamSpec::Kind::kVector && s.kind != ParamSpec::Kind::kNumber) {
    throw std::logic_error("parameter '" + key + "' is not numeric");
  }
  return numbers_.at(key);
}

void ParamSet::print(std::ostream& os, bool values) const {
  // Columns as wide as their widest entry, two spaces apart.
  size_t wk = 3, wd = 7, wu = 4;
  auto defaultOf = [&](const ParamSpec& s) {
    const bool numeric = s.kind == ParamSpec::Kind::kNumber || s.kind == ParamSpec::Kind::kVector;
    if (values) return numeric ? joined(numbers_.at(s.key)) : texts_.at(s.key);
    return numeric ? joined(s.number_default) : s.text_default;
  };
  for (const auto& s : specs_) {
    wk = std::max(wk, s.key.size());
    wd = std::max(wd, defaultOf(s).size());
    wu = std::max(wu, s.unit.size());
  }
  os << std::left << std::setw(wk + 2) << "key" << std::setw(wd + 2) << (values ? "value" : "default") << std::setw(wu + 2) << "unit"
     << "meaning\n";
  for (const auto& s : specs_) {
    std::string meaning = s.meaning;
    if (s.kind == ParamSpec::Kind::kChoice) {
      std::string list;
      for (const auto& c : s.choices) list += (list.empty() ? "" : "|") + c;
      meaning += " (" + list + ")";
    }
    if (!s.rangeText().empty()) meaning += " [" + s.rangeText() + "]";
    if (s.any_size) meaning += " (one value for every axis, or one per axis)";
    os << std::left << std::setw(wk + 2) << s.key << std::setw(wd + 2) << defaultOf(s) << std::setw(wu + 2)
       << (s.unit.empty() ? "-" : s.unit) << meaning << "\n";
  }
}

}  // namespace robosim::core
