#include "scenarios/run.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <cstdio>
#include <stdexcept>

#include "scenarios/refiner.h"

namespace robosim::scenarios {

namespace {
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}
}  // namespace

double Row::t() const { return log_->at(index_, log_->column("t")); }
int Row::trial() const { return static_cast<int>(log_->at(index_, log_->column("trial"))) - 1; }
double Row::operator[](const std::string& column) const { return log_->at(index_, log_->column(column)); }
namespace {
// The position of a declared column in this log; the name found there is compared with the handle's,
// so that a log of another schema is refused rather than read in the wrong place.
size_t position(const sim::Recorder& log, const Column& column) {
  const size_t i = column.index();
  if (i >= log.columns().size() || log.columns()[i] != column.name()) {
    throw std::logic_error("programming error: the log column handle '" + column.name() +
                           "' was resolved for a log of another schema");
  }
  return i;
}
}  // namespace

double Row::operator[](const Column& column) const { return log_->at(index_, position(*log_, column)); }

Eigen::VectorXd Row::get(const std::vector<std::string>& columns) const {
  Eigen::VectorXd v(columns.size());
  for (size_t i = 0; i < columns.size(); ++i) v[i] = (*this)[columns[i]];
  return v;
}

bool Run::exact() const {
  return settings_.integrator == sim::Integrator::kRK4 && settings_.timing == sim::ControlTiming::kContinuous;
}

std::pair<size_t, size_t> Run::rowsOf(int trial) const {
  size_t begin = log_.rows(), end = log_.rows();
  for (size_t r = 0; r < log_.rows(); ++r) {
    const int k = static_cast<int>(log_.at(r, trial_col_)) - 1;
    if (k == trial && begin == log_.rows()) begin = r;
    if (k > trial) {
      end = r;
      break;
    }
  }
  if (begin == log_.rows()) return {begin, begin};
  return {begin, end};
}

Row Run::first(int trial) const {
  const auto [b, e] = rowsOf(trial);
  if (b == e) throw std::out_of_range("trial " + std::to_string(trial + 1) + " has no logged rows");
  return Row(log_, b);
}

Row Run::last() const {
  if (log_.rows() == 0) throw std::out_of_range("the run has no logged rows");
  return Row(log_, log_.rows() - 1);
}

Row Run::lastOf(int trial) const {
  const auto [b, e] = rowsOf(trial);
  if (b == e) throw std::out_of_range("trial " + std::to_string(trial + 1) + " has no logged rows");
  return Row(log_, e - 1);
}

std::optional<Row> Run::at(double t_s, int trial) const {
  const auto [b, e] = rowsOf(trial);
  if (b == e) return std::nullopt;
  // Rows lie on the grid k dt from the trial's start.
  const long k = std::lround(t_s / settings_.dt_s);
  if (k < 0) return std::nullopt;
  const size_t r = b + static_cast<size_t>(k);
  if (r >= e) return std::nullopt;
  if (std::abs(log_.at(r, t_col_) - t_s) > 0.5 * settings_.dt_s + 1e-12) return std::nullopt;
  return Row(log_, r);
}

std::vector<double> Run::series(const Column& column, int trial) const { return seriesAt(position(log_, column), trial); }

std::vector<double> Run::series(const std::string& column, int trial) const { return seriesAt(log_.column(column), trial); }

std::vector<double> Run::seriesAt(size_t column, int trial) const {
  size_t b = 0, e = log_.rows();
  if (trial >= 0) std::tie(b, e) = rowsOf(trial);
  std::vector<double> out;
  out.reserve(e - b);
  for (size_t r = b; r < e; ++r) out.push_back(log_.at(r, column));
  return out;
}

const Run* Run::refined(int level) const {
  auto it = refined_.find(level);
  if (it != refined_.end()) return it->second.get();
  if (!refiner_) return nullptr;
  auto run = refiner_->rerun(level);
  const Run* p = run.get();
  refined_[level] = std::move(run);
  return p;
}

Run::Tolerance Run::tolerance(const std::function<Eigen::VectorXd(const Run&)>& quantity, double exact_tol) const {
  // Every scheme is measured, RK4 with continuous control too: it meets a closed form to
  // round-off only while dt is small against the closed loop's time constants.
  const Run* r1 = refined(1);
  if (!r1 || !r1->completed()) {
    return {exact_tol, "the rerun at dt/2 that measures the discretization error failed: tolerance not widened"};
  }
  const Eigen::VectorXd a0 = quantity(*this), a1 = quantity(*r1);
  const double d1 = (a0 - a1).lpNorm<Eigen::Infinity>();
  if (!(d1 > exact_tol / 4)) return {exact_tol, "a rerun at dt/2 agrees to " + fmt("%.3g", d1) + ": no discretization allowance"};
  const Run* r2 = refined(2);
  if (!r2 || !r2->completed()) {
    return {exact_tol, "the rerun at dt/4 that measures the discretization error failed: tolerance not widened"};
  }
  const double d2 = (a1 - quantity(*r2)).lpNorm<Eigen::Infinity>();
  // The Richardson estimate needs differences that shrink as dt does: growing ones mean the runs
  // are not in that regime, and nothing is widened. A slow order is bounded below by 0.5.
  const double p = d2 > 0 ? std::log2(d1 / d2) : 5.0;
  if (!(p > 0)) {
    return {exact_tol, "reruns at dt/2 and dt/4 do not converge (differences " + fmt("%.3g", d1) + ", " + fmt("%.3g", d2) +
                           "): dt is too coarse for a discretization estimate, tolerance not widened"};
  }
  const double q = std::clamp(p, 0.5, 5.0);
  const double err = d1 / (1 - std::pow(2.0, -q));
  return {exact_tol + 2 * err, "tolerance: 2x the Richardson estimate " + fmt("%.3g", err) +
                                   " of the discretization error, observed order " + fmt("%.2f", q) +
                                   " from reruns at dt/2 and dt/4"};
}

void replayStates(const Run& run, const mjModel* model, const std::function<void(const Row&, mjModel*, mjData*)>& f) {
  mjModel* m = mj_copyModel(nullptr, model);
  const core::ModelPtr model_guard(m);
  m->opt.enableflags |= mjENBL_ENERGY;
  mjData* d = mj_makeData(m);
  const core::DataPtr data_guard(d);
  const auto q = run.qColumns(), qd = run.qdColumns();
  for (size_t k = 0; k < run.log().rows(); ++k) {
    const Row row(run.log(), k);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = row[q[i]];
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = row[qd[i]];
    mj_fwdPosition(m, d);
    mj_fwdVelocity(m, d);
    f(row, m, d);
  }
}

PlotSeries trialSeries(const Run& run, std::string label, const std::string& column, PlotSeries::Style style,
                       int colour, int trial) {
  if (trial < 0) trial = run.trials() - 1;
  return {std::move(label), column, style, colour, false, {}, {}, trial};
}

}  // namespace robosim::scenarios
