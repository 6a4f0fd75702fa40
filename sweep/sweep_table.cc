#include "sweep/sweep_table.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/bounded_file.h"
#include "report/atomic_file.h"
#include "scenarios/params.h"

namespace robosim::sweep {

namespace {
const std::vector<std::string> kTail = {"passed", "failed", "skipped", "failed_checks", "status", "error", "wall_s"};
// A table of the 1e6 runs --max-runs allows, at a few hundred bytes a row.
constexpr std::size_t kMaxTableBytes = std::size_t(1) << 30;
}  // namespace

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> parseCsvLine(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

void SweepTable::add(const RunRow& r) {
  auto& cells = rows_[r.index];
  cells.clear();
  cells["index"] = std::to_string(r.index);
  for (size_t i = 0; i < swept_.size() && i < r.swept.size(); ++i) cells[swept_[i]] = r.swept[i];
  std::vector<std::string>& order = value_order_[r.index];
  order.clear();
  for (const auto& [column, value] : r.values) {
    cells[column] = value;
    order.push_back(column);
  }
  std::string names;
  for (const auto& n : r.failed_checks) names += (names.empty() ? "" : ";") + n;
  cells["passed"] = std::to_string(r.passed);
  cells["failed"] = std::to_string(r.failed);
  cells["skipped"] = std::to_string(r.skipped);
  cells["failed_checks"] = names;
  cells["status"] = r.status;
  cells["error"] = r.error;
  cells["wall_s"] = cell(r.wall_s);
}

std::map<std::string, long> SweepTable::statusCounts() const {
  std::map<std::string, long> n;
  for (const auto& [index, cells] : rows_) ++n[cells.at("status")];
  return n;
}

void SweepTable::load(const std::string& path, long runs, const std::function<std::vector<std::string>(long)>& swept_of) {
  std::string text;
  try {
    text = core::readBoundedFile(path, kMaxTableBytes);
  } catch (const core::FileReadError& e) {
    if (std::string(e.what()) == "no such file") return;  // nothing to resume
    throw scenarios::ParamError("--resume: cannot read " + path + ": " + e.what());
  }
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return;
  const std::vector<std::string> header = parseCsvLine(line);
  // index, the swept columns, values..., the tail.
  const bool shaped = header.size() >= 1 + swept_.size() + kTail.size() && header.front() == "index" &&
                      std::equal(swept_.begin(), swept_.end(), header.begin() + 1) &&
                      std::equal(kTail.begin(), kTail.end(), header.end() - static_cast<long>(kTail.size()));
  if (!shaped) {
    std::string want = "index";
    for (const auto& c : swept_) want += "," + c;
    throw scenarios::ParamError("--resume: " + path + " is not a table of this sweep (its columns begin '" +
                                line.substr(0, 80) + "', this sweep's '" + want + "'): another --out, or leave out --resume");
  }
  // Every row kept must be provably this sweep's: a whole row, an index of this sweep, once, and the
  // swept values of that index. Anything else is a table of another sweep, or edited by hand.
  const size_t first_value = 1 + swept_.size(), end_value = header.size() - kTail.size();
  for (long number = 2; std::getline(in, line); ++number) {
    const std::string row = path + " line " + std::to_string(number);
    const auto refuse = [&](const std::string& why) {
      throw scenarios::ParamError("--resume: " + row + " is not a row of this sweep: " + why +
                                  " (a table of another sweep, or edited by hand): --fresh starts the sweep again");
    };
    if (line.find('\0') != std::string::npos) refuse("it holds a NUL byte");
    const std::vector<std::string> cells = parseCsvLine(line);
    if (cells.size() != header.size()) refuse(std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    long index = -1;
    size_t used = 0;
    try {
      index = std::stol(cells[0], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != cells[0].size() || index < 0 || index >= runs) {
      refuse("its index '" + cells[0].substr(0, 40) + "' is not one of this sweep's runs 0.." + std::to_string(runs - 1));
    }
    if (rows_.count(index)) refuse("run " + std::to_string(index) + " appears twice");
    const std::vector<std::string> expected = swept_of(index);
    for (size_t k = 0; k < swept_.size() && k < expected.size(); ++k) {
      if (cells[1 + k] != expected[k]) {
        refuse("run " + std::to_string(index) + " has " + swept_[k] + " = " + cells[1 + k].substr(0, 40) + ", this sweep's run " +
               std::to_string(index) + " has " + swept_[k] + " = " + expected[k]);
      }
    }
    auto& kept = rows_[index];
    for (size_t i = 0; i < header.size(); ++i) kept[header[i]] = cells[i];
  }
  // Each row's value columns, as the row had them: an empty cell is a value the row did not have —
  // except in a column empty in every row (a value every run gives as ""), which stays a column of
  // the table, where it was (a resumed table is the uninterrupted one, byte for byte).
  std::vector<bool> all_empty(header.size(), true);
  for (const auto& [index, cells] : rows_) {
    for (size_t i = first_value; i < end_value; ++i) all_empty[i] = all_empty[i] && cells.at(header[i]).empty();
  }
  for (const auto& [index, cells] : rows_) {
    std::vector<std::string>& order = value_order_[index];
    for (size_t i = first_value; i < end_value; ++i) {
      if (!cells.at(header[i]).empty() || all_empty[i]) order.push_back(header[i]);
    }
  }
}

std::vector<std::string> SweepTable::columns() const {
  // The value columns in the order they first appear, by index.
  std::vector<std::string> values;
  std::set<std::string> seen;
  for (const auto& [index, order] : value_order_) {
    for (const auto& c : order) {
      if (seen.insert(c).second) values.push_back(c);
    }
  }
  std::vector<std::string> columns = {"index"};
  columns.insert(columns.end(), swept_.begin(), swept_.end());
  columns.insert(columns.end(), values.begin(), values.end());
  columns.insert(columns.end(), kTail.begin(), kTail.end());
  return columns;
}

std::string SweepTable::csv(bool timing) const {
  std::vector<std::string> columns = this->columns();
  if (!timing) columns.pop_back();  // wall_s, the tail's last
  std::ostringstream os;
  for (size_t i = 0; i < columns.size(); ++i) os << (i ? "," : "") << csvCell(columns[i]);
  os << "\n";
  for (const auto& [index, cells] : rows_) {
    for (size_t i = 0; i < columns.size(); ++i) {
      const auto it = cells.find(columns[i]);
      os << (i ? "," : "") << (it == cells.end() ? "" : csvCell(it->second));
    }
    os << "\n";
  }
  return os.str();
}

std::vector<double> SweepTable::numbers(const std::string& column) const {
  std::vector<double> out;
  for (const auto& [index, cells] : rows_) {
    const auto it = cells.find(column);
    double v = NAN;
    if (it != cells.end() && !scenarios::parseNumber(it->second, v)) v = NAN;
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> SweepTable::cells(const std::string& column) const {
  std::vector<std::string> out;
  for (const auto& [index, row] : rows_) {
    const auto it = row.find(column);
    out.push_back(it == row.end() ? std::string() : it->second);
  }
  return out;
}

std::vector<long> SweepTable::indices() const {
  std::vector<long> out;
  for (const auto& [index, cells] : rows_) out.push_back(index);
  return out;
}

void SweepTable::write(const std::string& path) const { report::writeFileAtomically(path, csv()); }

}  // namespace robosim::sweep
