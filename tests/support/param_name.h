// Names for parameterized tests, from their parameters (gtest allows letters, digits and '_').
#pragma once

#include <cctype>
#include <sstream>
#include <string>

namespace robosim::test {

// "--set KP=5 --duration 600 --dt 0.01" -> "KP_5_duration_600_dt_0_01": each run of other
// characters becomes one '_', and "--set" is dropped (most variants are --set lists).
inline std::string argsName(const std::string& args) {
  std::string text;
  for (size_t i = 0; i < args.size();) {
    if (args.compare(i, 5, "--set") == 0 && (i + 5 == args.size() || args[i + 5] == ' ')) {
      i += 5;
      continue;
    }
    text += args[i++];
  }
  std::string name;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      name += c;
    } else if (!name.empty() && name.back() != '_') {
      name += '_';
    }
  }
  while (!name.empty() && name.back() == '_') name.pop_back();
  return name.empty() ? "defaults" : name;
}

// The name generator of a suite whose parameter is that text (const char* or std::string).
struct NamedByArgs {
  template <class Info>
  std::string operator()(const Info& info) const {
    return argsName(info.param);
  }
};

// The name generator of a suite whose parameter prints itself (operator<<) as that text.
struct NamedByPrinted {
  template <class Info>
  std::string operator()(const Info& info) const {
    std::ostringstream os;
    os << info.param;
    return argsName(os.str());
  }
};

}  // namespace robosim::test
