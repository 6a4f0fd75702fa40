#include "sweep/sweep_spec.h"

#include <cmath>
#include <random>
#include <regex>

namespace robosim::sweep {

using scenarios::ParamError;

namespace {

double number(const std::string& token, const std::string& arg) {
  double v = 0;
  if (const char* problem = core::numberProblem(token, v)) {
    throw ParamError(arg + ": '" + token + "' " + problem);
  }
  if (!std::isfinite(v)) throw ParamError(arg + ": '" + token + "' must be finite");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t at; (at = s.find(sep, start)) != std::string::npos; start = at + 1) parts.push_back(s.substr(start, at - start));
  parts.push_back(s.substr(start));
  return parts;
}

// "KEY=SPEC" -> the key (with its component) and SPEC.
std::pair<SweptKey, std::string> keyAndSpec(const std::string& text, const std::string& option, const char* form) {
  const size_t eq = text.find('=');
  const std::string arg = option + " " + text;
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw ParamError(arg + ": expected " + form);
  }
  static const std::regex key_re("([A-Za-z_][A-Za-z0-9_]*)(\\[([0-9]+)\\])?");
  std::smatch m;
  const std::string key = text.substr(0, eq);
  if (!std::regex_match(key, m, key_re)) {
    throw ParamError(arg + ": '" + key + "' is not a parameter name or NAME[i] (a component of a vector parameter)");
  }
  if (m[3].matched && m[3].str().size() > 6) {
    throw ParamError(arg + ": the component " + key.substr(0, 40) + " is out of range (a vector has at most a few components)");
  }
  SweptKey k{m[1].str(), m[3].matched ? std::stoi(m[3].str()) : -1};
  return {k, text.substr(eq + 1)};
}

}  // namespace

GridAxis parseGrid(const std::string& text) {
  const auto [key, spec] = keyAndSpec(text, "--grid", "KEY=a:b:n or KEY=v1,v2,...");
  const std::string arg = "--grid " + text;
  GridAxis g{key, {}, text};
  if (spec.find(':') != std::string::npos) {
    const auto parts = split(spec, ':');
    if (parts.size() != 3) throw ParamError(arg + ": a range is a:b:n (from a to b in n values)");
    const double a = number(parts[0], arg), b = number(parts[1], arg), n = number(parts[2], arg);
    if (n < 1 || n != std::floor(n) || n > 1e6) throw ParamError(arg + ": n must be a whole number from 1 to 1e6, got '" + parts[2] + "'");
    if (n == 1 && a != b) throw ParamError(arg + ": one value (n = 1) needs a = b");
    for (long i = 0; i < static_cast<long>(n); ++i) g.values.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
  } else {
    for (const std::string& v : split(spec, ',')) g.values.push_back(number(v, arg));
  }
  return g;
}

RandomAxis parseRandom(const std::string& text) {
  const auto [key, spec] = keyAndSpec(text, "--random", "KEY=uniform(a,b), KEY=normal(mu,sigma) or KEY=choice(v1,v2,...)");
  const std::string arg = "--random " + text;
  static const std::regex dist_re("(uniform|normal|choice)\\((.*)\\)");
  std::smatch m;
  if (!std::regex_match(spec, m, dist_re)) {
    throw ParamError(arg + ": '" + spec + "' is not uniform(a,b), normal(mu,sigma) or choice(v1,v2,...)");
  }
  RandomAxis r{key, RandomAxis::Kind::kUniform, 0, 0, {}, text};
  std::vector<double> args;
  for (const std::string& v : split(m[2].str(), ',')) args.push_back(number(v, arg));
  const std::string kind = m[1].str();
  if (kind == "choice") {
    r.kind = RandomAxis::Kind::kChoice;
    r.choices = args;
    return r;
  }
  if (args.size() != 2) throw ParamError(arg + ": " + kind + " takes two numbers");
  r.a = args[0];
  r.b = args[1];
  if (kind == "uniform") {
    if (!(r.b > r.a)) throw ParamError(arg + ": uniform(a,b) needs a < b");
  } else {
    r.kind = RandomAxis::Kind::kNormal;
    if (!(r.b > 0)) throw ParamError(arg + ": normal(mu,sigma) needs sigma > 0");
  }
  return r;
}

long runCount(const SweepSpec& spec, long limit) {
  double n = spec.random.empty() ? 1 : static_cast<double>(spec.samples);
  for (const GridAxis& g : spec.grid) n *= static_cast<double>(g.values.size());
  if (n > static_cast<double>(limit)) {
    throw ParamError("the sweep would make " + core::shortNumber(n) + " runs, above the " + std::to_string(limit) +
                     " of --max-runs: fewer grid values or samples, or raise --max-runs");
  }
  return static_cast<long>(n);
}

RunPoint runPoint(const SweepSpec& spec, long index) {
  RunPoint p;
  p.index = index;
  const long samples = spec.random.empty() ? 1 : spec.samples;
  // The last grid axis varies fastest; the samples of a point are consecutive runs.
  long rest = index / samples;
  std::vector<double> grid(spec.grid.size());
  for (size_t i = spec.grid.size(); i-- > 0;) {
    const long n = static_cast<long>(spec.grid[i].values.size());
    grid[i] = spec.grid[i].values[rest % n];
    rest /= n;
  }
  for (size_t i = 0; i < spec.grid.size(); ++i) p.values.emplace_back(spec.grid[i].target, grid[i]);
  if (spec.random.empty()) return p;
  // A generator of the seed and this run's index only: the same draws whoever makes the run.
  std::seed_seq seq{static_cast<uint32_t>(spec.seed), static_cast<uint32_t>(spec.seed >> 32),
                    static_cast<uint32_t>(index), static_cast<uint32_t>(static_cast<uint64_t>(index) >> 32)};
  std::mt19937_64 rng(seq);
  for (const RandomAxis& r : spec.random) {
    double v = 0;
    switch (r.kind) {
      case RandomAxis::Kind::kUniform: v = std::uniform_real_distribution<double>(r.a, r.b)(rng); break;
      case RandomAxis::Kind::kNormal: v = std::normal_distribution<double>(r.a, r.b)(rng); break;
      case RandomAxis::Kind::kChoice:
        v = r.choices[std::uniform_int_distribution<size_t>(0, r.choices.size() - 1)(rng)];
        break;
    }
    // Rounded as a variant sheet prints it, so that what it prints is what ran.
    if (spec.decimals >= 0) v = std::round(v * std::pow(10.0, spec.decimals)) / std::pow(10.0, spec.decimals);
    p.values.emplace_back(r.target, v);
  }
  return p;
}

std::vector<std::string> sweptColumns(const SweepSpec& spec) {
  std::vector<std::string> c;
  for (const GridAxis& g : spec.grid) c.push_back(g.target.column());
  for (const RandomAxis& r : spec.random) c.push_back(r.target.column());
  return c;
}

void applyPoint(const RunPoint& point, scenarios::ParamSet& params) {
  for (const auto& [target, value] : point.values) {
    const std::string where = "the sweep's " + target.column();
    const scenarios::ParamSpec* spec = nullptr;
    for (const auto& s : params.specs()) {
      if (s.key == target.key) spec = &s;
    }
    // set() names the valid keys of an unknown one.
    if (!spec) params.set(target.key, core::shortNumber(value), where);
    if (spec->kind != scenarios::ParamSpec::Kind::kNumber && spec->kind != scenarios::ParamSpec::Kind::kVector) {
      throw ParamError(where + ": '" + target.key + "' is not a number or a vector (see --list-params)");
    }
    std::vector<double> v = params.numbers(target.key);
    if (target.component >= 0 && spec->kind == scenarios::ParamSpec::Kind::kNumber) {
      throw ParamError(where + ": '" + target.key + "' is a number, not a vector: sweep " + target.key + ", not " + target.key + "[" +
                       std::to_string(target.component) + "]");
    }
    if (target.component < 0) {
      if (spec->kind == scenarios::ParamSpec::Kind::kVector && v.size() != 1) {
        throw ParamError(where + ": '" + target.key + "' is a vector of " + std::to_string(v.size()) +
                         ": sweep one component, " + target.key + "[i]");
      }
      v = {value};
    } else if (target.component >= static_cast<int>(v.size())) {
      throw ParamError(where + ": '" + target.key + "' has " + std::to_string(v.size()) + " components (0 to " +
                       std::to_string(static_cast<long>(v.size()) - 1) + ")");
    } else {
      v[target.component] = value;
    }
    params.setNumbers(target.key, v, where);
  }
}

}  // namespace robosim::sweep
