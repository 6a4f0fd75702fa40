#include "sim/recorder.h"

#include <charconv>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace robosim::sim {

Recorder::Recorder(std::vector<std::string> columns) : columns_(std::move(columns)), width_(columns_.size()) {
  for (size_t i = 0; i < columns_.size(); ++i) index_.emplace(columns_[i], i);
}

void Recorder::addRow(const std::vector<double>& values) {
  if (!appended_.empty()) throw std::logic_error("Recorder::addRow() after appendColumn()");
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("recorder row has " + std::to_string(values.size()) + " values, expected " +
                                std::to_string(columns_.size()));
  }
  data_.insert(data_.end(), values.begin(), values.end());
}

void Recorder::appendColumn(const std::string& name, const std::vector<double>& values) {
  if (values.size() != rows()) {
    throw std::invalid_argument("column '" + name + "' has " + std::to_string(values.size()) + " values, the log " +
                                std::to_string(rows()) + " rows");
  }
  if (hasColumn(name)) throw std::invalid_argument("log already has a column '" + name + "'");
  index_.emplace(name, columns_.size());
  columns_.push_back(name);
  appended_.push_back(values);
}

bool Recorder::hasColumn(const std::string& name) const { return index_.count(name) > 0; }

size_t Recorder::column(const std::string& name) const {
  if (traced_) traced_->insert(name);
  const auto it = index_.find(name);
  if (it != index_.end()) return it->second;
  requireColumns({name}, "a reader");
  return 0;  // not reached
}

void Recorder::requireColumns(const std::vector<std::string>& names, const std::string& who) const {
  for (const std::string& name : names) {
    if (name.empty() || index_.count(name)) continue;
    std::string have;
    for (const auto& c : columns_) have += (have.empty() ? "" : ", ") + c;
    throw UnknownColumnError("programming error: " + who + " reads the log column '" + name +
                             "', which the log does not have; its columns: " + have);
  }
}

std::vector<double> Recorder::series(const std::string& name) const {
  const size_t c = column(name);
  std::vector<double> out(rows());
  for (size_t r = 0; r < out.size(); ++r) out[r] = at(r, c);
  return out;
}

void Recorder::writeCsv(const std::string& path, const std::vector<bool>& keep) const {
  if (!keep.empty() && keep.size() != rows()) throw std::invalid_argument("writeCsv: keep has the wrong size");
  errno = 0;
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  for (size_t i = 0; i < columns_.size(); ++i) f << (i ? "," : "") << columns_[i];
  f << "\n";
  // One row at a time into a buffer; each number as the shortest text that reads back as the same
  // double (std::to_chars: exact, and several times faster than printf's %.17g).
  std::string line;
  char buf[32];
  for (size_t r = 0; r < rows() && f; ++r) {
    if (!keep.empty() && !keep[r]) continue;
    line.clear();
    for (size_t c = 0; c < columns_.size(); ++c) {
      if (c) line += ',';
      const double v = at(r, c);
      if (std::isnan(v)) {
        line += "nan";  // not "-nan"
        continue;
      }
      const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
      line.append(buf, ec == std::errc() ? end : buf);
    }
    line += '\n';
    f << line;
  }
  f.flush();
  if (!f) throw std::runtime_error("error while writing " + path + ": " + std::strerror(errno ? errno : EIO));
}

}  // namespace robosim::sim
