// Parameters of a scenario or a controller: declared once (key, kind, default, unit, meaning,
// range), overridden from --config YAML, --set KEY=VALUE (--controller-set for a controller's) or
// by the exercise itself, validated with messages that name the key and what was expected.
// No JSON or YAML here: scenarios/params_json.h writes a ParamSet as JSON, scenarios/config_file.h
// reads YAML into one.
#pragma once

#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace robosim::core {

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
// A number as messages and notes show it: six significant digits ("1e+300", not 300 digits).
std::string shortNumber(double v);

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
  double max = std::numeric_limits<double>::infinity();   // every element must be <= max
  // kVector: any number of entries >= 1 (a controller's per-axis gains: one value for every axis, or
  // one per axis, which the controller checks against its task); else exactly the default's count.
  bool any_size = false;

  static ParamSpec number(std::string key, double def, std::string unit, std::string meaning);
  static ParamSpec vector(std::string key, std::vector<double> def, std::string unit, std::string meaning);
  static ParamSpec choice(std::string key, std::string def, std::vector<std::string> choices, std::string meaning);
  static ParamSpec text(std::string key, std::string def, std::string meaning);
  ParamSpec& positive() { min = 0; min_exclusive = true; return *this; }
  ParamSpec& nonNegative() { min = 0; min_exclusive = false; return *this; }
  ParamSpec& atMost(double v) { max = v; return *this; }
  ParamSpec& anySize() { any_size = true; return *this; }
  // "0 ... inf", "> 0", "" (no bound): the range as --list-params prints it.
  std::string rangeText() const;
};

// What is wrong with a parameter's declaration that came from outside (a plug-in's describe(), a
// Python controller's robosim.Param): "" when nothing. Its key must be a name --set can give (letters,
// digits and _, not starting with a digit: not "", "a b", "kp=1" or "k\nx"), and its numeric default
// finite.
std::string specProblem(const ParamSpec& spec);

class ParamSet {
 public:
  explicit ParamSet(std::vector<ParamSpec> specs);

  // Parses and validates `value` for `key`. origin names where it came from
  // ("--set", "config.yaml") in error messages. Throws ParamError.
  void set(const std::string& key, const std::string& value, const std::string& origin);
  // Applies "KEY=VALUE"; `option` names the flag in messages ("--set", "--controller-set").
  void setAssignment(const std::string& assignment, const std::string& option = "--set");
  // Typed values (a scenario giving its controller the exercise's gains), validated as set() does.
  void setNumbers(const std::string& key, const std::vector<double>& values, const std::string& origin);
  void setNumbers(const std::string& key, const Eigen::VectorXd& values, const std::string& origin);
  void setText(const std::string& key, const std::string& value, const std::string& origin) { set(key, value, origin); }
  bool has(const std::string& key) const;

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

  // The value of a number or vector parameter, and of a choice or text one.
  const std::vector<double>& numbers(const std::string& key) const;
  // --list-params: key, default (or, with `values`, the value in effect), unit, meaning.
  void print(std::ostream& os, bool values = false) const;
  const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  const ParamSpec& spec(const std::string& key) const;
  std::string validKeys() const;
  void assignNumbers(const ParamSpec& s, std::vector<double> values, const std::string& text, const std::string& where);

  std::vector<ParamSpec> specs_;
  std::map<std::string, std::vector<double>> numbers_;
  std::map<std::string, std::string> texts_;
  std::map<std::string, bool> set_keys_;
};

}  // namespace robosim::core
