// Scenario parameters: declared once (key, kind, default, unit, meaning, validator),
// overridden from --config YAML and --set KEY=VALUE, validated with messages that name
// the key and what was expected.
#pragma once

#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace robosim::scenarios {

// Bad parameter input (exit code 2).
class ParamError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Parses one number in decimal notation (nan and inf included, so that callers can say "must be
// finite"); the whole token must be consumed. False for anything else, hexadecimal included.
bool parseNumber(const std::string& token, double& out);
// What is wrong with token as a number ("is not a number", "is too large ...", "is too small ..."),
// or nullptr when it parses (into out).
const char* numberProblem(const std::string& token, double& out);

struct ParamSpec {
  enum class Kind { kNumber, kVector, kChoice, kText };
  std::string key;
  Kind kind = Kind::kNumber;
  std::vector<double> number_default;  // kNumber (1 value) / kVector
  std::string text_default;            // kChoice / kText
  std::vector<std::string> choices;    // kChoice
  std::string unit;
  std::string meaning;
  double min = -std::numeric_limits<double>::infinity();  // every element must be >= min
  bool min_exclusive = false;                              // ... or > min

  static ParamSpec number(std::string key, double def, std::string unit, std::string meaning);
  static ParamSpec vector(std::string key, std::vector<double> def, std::string unit, std::string meaning);
  static ParamSpec choice(std::string key, std::string def, std::vector<std::string> choices, std::string meaning);
  static ParamSpec text(std::string key, std::string def, std::string meaning);
  ParamSpec& positive() { min = 0; min_exclusive = true; return *this; }
  ParamSpec& nonNegative() { min = 0; min_exclusive = false; return *this; }
};

class ParamSet {
 public:
  explicit ParamSet(std::vector<ParamSpec> specs);

  // Parses and validates `value` for `key`. origin names where it came from
  // ("--set", "config.yaml") in error messages. Throws ParamError.
  void set(const std::string& key, const std::string& value, const std::string& origin);
  // Applies "KEY=VALUE".
  void setAssignment(const std::string& assignment);
  // Applies every key of a YAML mapping (scalars, or sequences for vectors).
  void loadYaml(const std::string& path);

  double number(const std::string& key) const;
  Eigen::VectorXd vector(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  bool wasSet(const std::string& key) const { return set_keys_.count(key) > 0; }
  // The keys a --set or --config gave, sorted.
  std::vector<std::string> setKeys() const {
    std::vector<std::string> keys;
    for (const auto& [k, given] : set_keys_) {
      if (given) keys.push_back(k);
    }
    return keys;
  }

  nlohmann::json toJson() const;
  void print(std::ostream& os) const;  // --list-params
  const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  const ParamSpec& spec(const std::string& key) const;
  std::string validKeys() const;

  std::vector<ParamSpec> specs_;
  std::map<std::string, std::vector<double>> numbers_;
  std::map<std::string, std::string> texts_;
  std::map<std::string, bool> set_keys_;
};

}  // namespace robosim::scenarios
