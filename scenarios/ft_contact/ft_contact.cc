// Scenario ft_contact (seed 003 ex. 1): a contact force on a face of a link with a force/torque
// sensor at its proximal end. MuJoCo computes the sensor's readings (sensors ft_force, ft_torque
// of models/ft_link.xml) with the link's weight on; a tare (the mean of readings without contact)
// removes the weight, the signs are turned into the exercise's convention (the wrench the link
// transmits), and the contact point is recovered from the wrench: the minimum-norm point of the
// line of action, r_min = S(f) mu / |f|^2, and its intersection with a face of the link, within the
// face's bounds. The sensor is read at every dt while the force acts, each reading with Gaussian
// noise of the given standard deviation.
#include <algorithm>
#include <cmath>
#include <random>

#include "core/mujoco_handles.h"
#include "scenarios/catalog.h"

namespace robosim::scenarios {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// The link's box in the sensor frame and its six faces.
struct LinkBox {
  Vector3d centre, half;  // [m], sensor frame
  struct Face {
    std::string name;  // "+x", "-x", ... (outward normal)
    int axis;
    double sign;
  };
  static const std::vector<Face>& faces() {
    static const std::vector<Face> f = {{"+x", 0, 1}, {"-x", 0, -1}, {"+y", 1, 1}, {"-y", 1, -1}, {"+z", 2, 1}, {"-z", 2, -1}};
    return f;
  }
  // How far p lies outside the face's rectangle (0 inside), the face's own axis not counted.
  double outside(const Face& f, const Vector3d& p) const {
    if (!p.allFinite()) return INFINITY;
    double d = 0;
    for (int a = 0; a < 3; ++a) {
      if (a != f.axis) d = std::max(d, std::abs(p[a] - centre[a]) - half[a]);
    }
    return std::max(d, 0.0);
  }
  // The signed distance of p from the box's surface: > 0 outside, < 0 inside.
  double offSurface(const Vector3d& p) const {
    const Vector3d q = (p - centre).cwiseAbs() - half;
    const double out = q.cwiseMax(0.0).norm();
    return out > 0 ? out : q.maxCoeff();
  }
};

// The contact point recovered from a wrench (f, mu) in the exercise's convention.
struct Estimate {
  bool valid = false;      // |f| > 0 and a face crossed within bounds
  Vector3d r_min = Vector3d::Constant(NAN), p = Vector3d::Constant(NAN);
  double lambda = NAN;
  std::string face;        // the face chosen
  double outside_m = NAN;  // how far the point lies outside that face's bounds
  std::string crossed;     // the faces crossed within bounds, with lambda
};

// face: a face name, or "auto": of the faces crossed within bounds, the one where f points into the
// link (a push: the line's entry point).
Estimate estimate(const LinkBox& box, const Vector3d& f, const Vector3d& mu, const std::string& face, double tol_m) {
  Estimate e;
  const double f2 = f.squaredNorm();
  if (!(f2 > 0)) return e;
  e.r_min = f.cross(mu) / f2;  // S(f) mu / |f|^2, eq. (10)
  double best_outside = INFINITY;
  for (const LinkBox::Face& F : LinkBox::faces()) {
    if (f[F.axis] == 0) continue;  // parallel to the face
    const double plane = box.centre[F.axis] + F.sign * box.half[F.axis];
    const double lambda = (plane - e.r_min[F.axis]) / f[F.axis];
    const Vector3d p = e.r_min + lambda * f;
    const double out = box.outside(F, p);
    if (out <= tol_m) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%s%s (lambda %.4g)", e.crossed.empty() ? "" : ", ", F.name.c_str(), lambda);
      e.crossed += buf;
    }
    const bool wanted = face == "auto" ? (out <= tol_m && F.sign * f[F.axis] < 0) : F.name == face;
    if (wanted && out < best_outside) {
      best_outside = out;
      e.p = p;
      e.lambda = lambda;
      e.face = F.name;
      e.outside_m = out;
    }
  }
  e.valid = !e.face.empty() && e.outside_m <= tol_m;
  return e;
}

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class FtContactAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const FtContactAssessment>& self, const Setup& s) {
    const ParamSet& P = s.params;
    f_c_ = vec3(P, "contact_force");
    p_c_ = vec3(P, "contact_point");
    face_ = P.text("face");
    noise_ = P.number("noise");
    for (const char* key : {"seed", "tare_samples"}) {
      const double v = P.number(key);
      if (v != std::floor(v) || v > 1e9) throw ParamError(std::string(key) + " must be a whole number (up to 1e9), got " + core::shortNumber(v));
    }
    seed_ = static_cast<unsigned long>(P.number("seed"));
    tare_n_ = static_cast<int>(P.number("tare_samples"));
    tol_ = P.number("bounds_tol");
    setUp(s.plant, P.number("g0"));
    if (!(f_c_.norm() >= 1e-6 && f_c_.norm() <= 1e6)) {
      throw ParamError("contact_force must be between 1e-6 and 1e6 N in magnitude (smaller is lost against the tared "
                       "weight, larger overflows the wrench's squares), got |f| = " + core::shortNumber(f_c_.norm()));
    }
    if (P.number("g0") > 1e3) throw ParamError("g0 must be at most 1e3 m/s^2, got " + core::shortNumber(P.number("g0")));
    const double off = box_.offSurface(p_c_);
    if (std::abs(off) > 1e-9) {
      char msg[320];
      std::snprintf(msg, sizeof(msg),
                    "contact_point (%g, %g, %g) is %g m %s the link's surface: the link occupies [%g, %g] x [%g, %g] x "
                    "[%g, %g] m in the sensor frame",
                    p_c_[0], p_c_[1], p_c_[2], std::abs(off), off > 0 ? "outside" : "inside",
                    box_.centre[0] - box_.half[0], box_.centre[0] + box_.half[0], box_.centre[1] - box_.half[1],
                    box_.centre[1] + box_.half[1], box_.centre[2] - box_.half[2], box_.centre[2] + box_.half[2]);
      throw ParamError(msg);
    }
    Plan plan;
    plan.sample_at_rest = true;
    // The readings are drawn once (one seeded noise sequence) for all the columns.
    const auto readings = sharedPass<Readings>([self](const Run& r) { return self->readings(r); });
    const auto column = [readings](int c) { return [readings, c](const Run& r) { return readings(r).samples.at(c); }; };
    const char* names[kColumns] = {"f_x",     "f_y",       "f_z",       "mu_x",      "mu_y",      "mu_z",
                                   "p_est_x", "p_est_y",   "p_est_z",   "p_err",     "p_err_mean", "loa_x",
                                   "loa_y",   "loa_z",     "f_dir_x",   "f_dir_y",   "f_dir_z",   "f_mean_x",
                                   "f_mean_y", "f_mean_z", "mu_mean_x", "mu_mean_y", "mu_mean_z"};
    const char* units[kColumns] = {"N", "N", "N", "N m", "N m", "N m", "m", "m", "m", "m", "m", "m",
                                   "m", "m", "",  "",    "",    "N",   "N", "N", "N m", "N m", "N m"};
    for (int c = 0; c < kColumns; ++c) plan.derived.push_back({names[c], units[c], column(c)});
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    // The exact wrench and estimate: one reading without noise (the tare exact too).
    const Wrench w = read(true) - read(false);  // contact minus tare, MuJoCo's convention
    const Vector3d f_s = -w.f, mu_s = -w.mu;
    // With noise the values are the measurement's (the mean of the noisy readings, tared by the noisy
    // tare) and the checks are on the noise-free reading, named *_noise_free.
    const bool noisy = noise_ > 0;
    const std::string sfx = noisy ? "_noise_free" : "";
    const Readings R = readings(run);
    const Samples& S = R.samples;
    r.value("tare_force", Vector3d(-R.tare.f));
    r.value("tare_torque", Vector3d(-R.tare.mu));
    r.check("tare_force", weight_, Vector3d(-read(false).f), 1e-9 * (1 + weight_.norm()),
            "the link's weight m g (model mass, g0) in the sensor frame vs MuJoCo's ft_force without contact (negated: "
            "the exercise's convention)");
    r.check("tare_torque", Vector3d(com_.cross(weight_)), Vector3d(-read(false).mu), 1e-9 * (1 + weight_.norm()),
            "p_com x m g about the sensor origin vs MuJoCo's ft_torque without contact (negated)");
    const size_t last = S.at(0).size() - 1;
    const Vector3d f_mean(S[kFMean][last], S[kFMean + 1][last], S[kFMean + 2][last]);
    const Vector3d mu_mean(S[kMuMean][last], S[kMuMean + 1][last], S[kMuMean + 2][last]);
    r.value("f_s", noisy ? f_mean : f_s);
    r.value("mu_s", noisy ? mu_mean : mu_s);
    r.check("f_s" + sfx, f_c_, f_s, 1e-9 * (1 + f_c_.norm()), "eq. (6): f_s = f_c, the applied force (xfrc_applied) vs the tared reading");
    r.check("mu_s" + sfx, Vector3d(p_c_.cross(f_c_)), mu_s, 1e-9 * (1 + p_c_.norm() * f_c_.norm()),
            "eq. (7): mu_s = p_c x f_c by hand vs the tared reading");
    const Estimate e = estimate(box_, f_s, mu_s, face_, tol_);
    const Estimate measured = noisy ? estimate(box_, f_mean, mu_mean, face_, tol_) : e;
    r.value("r_min", measured.r_min);
    r.value("r_min_norm", measured.r_min.norm());
    // The foot of the perpendicular from the origin to the line through p_c along f_c.
    const Vector3d u = f_c_.normalized(), foot = p_c_ - p_c_.dot(u) * u;
    r.check("r_min" + sfx, foot, e.r_min, 1e-9, "the foot of the perpendicular from the sensor origin to the line through p_c along f_c "
                                          "(geometry) vs S(f_s) mu_s / |f_s|^2 of eq. (10)");
    r.value("lambda_c", measured.lambda);
    r.value("face", measured.face);
    r.value("faces_crossed", measured.crossed);
    r.value("p_c_est", measured.p);
    r.value("p_c_err", (measured.p - p_c_).norm());
    bool tangent = false;
    for (const LinkBox::Face& F : LinkBox::faces()) {
      const double plane = box_.centre[F.axis] + F.sign * box_.half[F.axis];
      if (std::abs(p_c_[F.axis] - plane) <= 1e-9 && box_.outside(F, p_c_) <= 1e-9 &&
          std::abs(f_c_[F.axis]) <= 1e-12 * f_c_.norm()) {
        tangent = true;
      }
    }
    if (tangent) {
      r.notApplicable("p_c_est" + sfx, "the force is tangent to its face: the wrench does not determine the contact point");
    } else r.check("p_c_est" + sfx, p_c_, e.p, 1e-9, "the applied contact point vs the line of action intersected with face " + face_ +
                                            " (eq. 11-13)");
    if (!e.valid) {
      char msg[320];
      if (e.face.empty()) {
        std::snprintf(msg, sizeof(msg), "the line of action is parallel to face %s and never crosses its plane; faces it "
                                        "crosses within bounds: %s", face_.c_str(), e.crossed.empty() ? "none" : e.crossed.c_str());
      } else {
        std::snprintf(msg, sizeof(msg), "the line of action crosses face %s %.3g m outside its bounds; faces it crosses "
                                        "within bounds: %s", face_.c_str(), e.outside_m, e.crossed.empty() ? "none" : e.crossed.c_str());
      }
      r.note(msg);
    }
    // A contact can only push: say so when the applied force pulls on the face it acts on.
    for (const LinkBox::Face& F : LinkBox::faces()) {
      const double plane = box_.centre[F.axis] + F.sign * box_.half[F.axis];
      if (std::abs(p_c_[F.axis] - plane) > 1e-9 || box_.outside(F, p_c_) > 1e-9) continue;
      if (std::abs(f_c_[F.axis]) <= 1e-12 * f_c_.norm()) {
        r.note("the applied force is tangent to face " + F.name + ": its line of action lies in the face's plane, so "
               "every point of the line on the face fits the wrench and the contact point cannot be told from it");
      } else if (F.sign * f_c_[F.axis] > 0) {
        char msg[320];
        std::snprintf(msg, sizeof(msg),
                      "the applied force pulls on face %s (f . n_out = %g N > 0), which a real contact cannot do; "
                      "face=auto assumes a push and recovers the line's entry point instead",
                      F.name.c_str(), F.sign * f_c_[F.axis]);
        r.note(msg);
      }
    }

    // With noise: the spread of each reading's estimate about the mean wrench's (the tare's own error,
    // common to all readings, cancels) against the first-order prediction.
    const size_t n = S.at(kPErr).size();
    double sq = 0, spread = 0;
    int valid = 0;
    for (size_t k = 0; k < n; ++k) {
      const Vector3d p(S[kPEst][k], S[kPEst + 1][k], S[kPEst + 2][k]);
      if (!p.allFinite()) continue;
      sq += S[kPErr][k] * S[kPErr][k];
      spread += (p - (site_p_ + site_R_ * measured.p)).squaredNorm();
      ++valid;
    }
    r.value("noise", noise_);
    r.value("readings", static_cast<int>(n));
    if (noisy) {
      r.value("readings_without_estimate", static_cast<int>(n) - valid);
      if (valid < static_cast<int>(n)) {
        r.note(std::to_string(n - valid) + " of " + std::to_string(n) + " readings give no contact point (the line of "
               "action misses the face) and are left out of the statistics");
      }
      if (valid == 0 || !measured.p.allFinite()) {
        // Every headline value of the noisy run is undefined: a failed check says so, not an ok run of nulls.
        r.check("noisy_estimate_defined", 1.0, 0.0, 0,
                "a contact point from the noisy readings (1 = defined) vs none: with noise " + core::shortNumber(noise_) +
                    " no reading's line of action, nor the mean wrench's, gives one");
      }
      const double rms = valid ? std::sqrt(sq / valid) : NAN, spread_rms = valid ? std::sqrt(spread / valid) : NAN;
      r.value("p_c_err_rms", rms);
      r.value("p_c_spread_rms", spread_rms);
      const double predicted = noise_ * estimatorSensitivity(f_s, mu_s);
      r.value("p_c_spread_rms_predicted", predicted);
      const double tol = predicted * (4 / std::sqrt(2.0 * std::max(valid, 1)) + 0.02);
      if (predicted > 0.05 * box_.half.minCoeff() * 2) {
        r.notApplicable("p_c_spread_rms", "the predicted spread exceeds 5 % of the link's section: outside the "
                                          "first-order regime the prediction is for");
      } else {
        r.check("p_c_spread_rms", predicted, spread_rms, tol,
                "the first-order prediction sigma ||d p_c / d(f, mu)||_F (the estimator's Jacobian by central "
                "differences) vs the RMS spread of the per-reading estimates about the mean wrench's; tolerance "
                "4 / sqrt(2 n) + 2 % of it for the sampling error of n = " + std::to_string(valid) + " readings");
      }
    }
  }

  Visuals visuals(const Run&) const override {
    Visuals v;
    // The applied force: an arrow ending at the contact point (sensor frame = world here).
    const Vector3d W_pc = site_p_ + site_R_ * p_c_, W_u = site_R_ * f_c_.normalized();
    const Vector3d side = W_u.cross(std::abs(W_u.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX()).normalized();
    const double L = 0.3;
    const std::array<float, 4> red{0.85f, 0.1f, 0.1f, 1};
    // A push is drawn coming from outside onto p_c, a pull leaving p_c outwards: either way outside the link.
    const Vector3d probe = p_c_ + 1e-3 * f_c_.normalized();
    const bool push = box_.offSurface(probe) < 0;
    const Vector3d tail = push ? W_pc - L * W_u : W_pc, tip = push ? W_pc : W_pc + L * W_u;
    v.lines = arrow(tail, tip, side, 0.08, 0.04, red, 0.012);
    // The line of action of the current reading, and its recovered contact point.
    MovingSegment loa;
    loa.origin = {"loa_x", "loa_y", "loa_z"};
    loa.direction = {"f_dir_x", "f_dir_y", "f_dir_z"};
    loa.length_m = 1.6;
    loa.rgba = {0.1f, 0.3f, 0.9f, 1};
    loa.width_m = 0.006;
    v.segments = {loa};
    v.marker_columns = {"p_est_x", "p_est_y", "p_est_z"};
    v.marker_radius_m = 0.025;
    v.hud = {{"f_s x [N]", "f_x"},       {"f_s y [N]", "f_y"},       {"f_s z [N]", "f_z"}, {"p_c est x [m]", "p_est_x"},
             {"p_c est y [m]", "p_est_y"}, {"p_c est z [m]", "p_est_z"}, {"|error| [m]", "p_err"}};
    v.frame_points = {Vector3d(-0.4, -0.4, -0.1), Vector3d(0.4, 0.4, 1.1)};
    v.view = View::kOblique;
    // Looking across the line of action (perpendicular to the force's horizontal part), from the
    // side of the contact's face where that leaves a choice.
    const Vector3d h(W_u.x(), W_u.y(), 0);
    if (h.norm() > 1e-6) {
      Vector3d look = Vector3d(h.y(), -h.x(), 0).normalized();
      const Vector3d out = W_pc - (site_p_ + site_R_ * box_.centre), out_h(out.x(), out.y(), 0);
      if (look.dot(out_h) > 0) look = -look;  // the camera on the face's side
      // Turned part of the way towards the face, so that it is not seen edge-on.
      if (out_h.norm() > 1e-9) look = (look - 0.6 * out_h.normalized()).normalized();
      v.azimuth_deg = std::atan2(look.y(), look.x()) * 180 / M_PI;
    }
    v.plots = {
        {"p_c_estimates.png", "Contact point recovered from each reading", "p_c [m]",
         {{"x", "p_est_x", kMeasured, 0}, {"y", "p_est_y", kMeasured, 1}, {"z", "p_est_z", kMeasured, 2}}},
        {"p_c_error.png", "Error of the recovered contact point", "|p_c,est - p_c| [m]",
         {{"each reading", "p_err", kMeasured, 0}, {"from the mean wrench so far", "p_err_mean", kMeasured, 1}}},
        {"wrench.png", "Tared wrench, exercise convention (f_s, mu_s)", "[N], [N m]",
         {{"f_x", "f_x", kMeasured, 0}, {"f_y", "f_y", kMeasured, 1}, {"f_z", "f_z", kMeasured, 2},
          {"mu_x", "mu_x", kDesired, 0}, {"mu_y", "mu_y", kDesired, 1}, {"mu_z", "mu_z", kDesired, 2}}},
        sweepPlot(),
    };
    return v;
  }

 private:
  static constexpr int kColumns = 23;
  static constexpr int kPEst = 6, kPErr = 9, kPErrMean = 10, kFMean = 17, kMuMean = 20;
  using Samples = std::vector<std::vector<double>>;
  struct Wrench {
    Vector3d f, mu;  // MuJoCo's convention: the mount on the link, sensor frame
    Wrench operator-(const Wrench& o) const { return {f - o.f, mu - o.mu}; }
  };

  static Vector3d vec3(const ParamSet& P, const std::string& key) {
    const VectorXd v = P.vector(key);
    if (v.size() != 3) throw ParamError(key + " must have 3 components, got " + std::to_string(v.size()));
    return v;
  }

  // A copy of the plant with the link's weight on; the sensor frame, the link's box and the weight.
  void setUp(const mjModel* plant, double g0) {
    model_.reset(mj_copyModel(nullptr, plant));
    mjModel* m = model_.get();
    m->opt.gravity[0] = m->opt.gravity[1] = 0;
    m->opt.gravity[2] = -g0;
    data_.reset(mj_makeData(m));
    site_ = mj_name2id(m, mjOBJ_SITE, "ft");
    force_ = mj_name2id(m, mjOBJ_SENSOR, "ft_force");
    torque_ = mj_name2id(m, mjOBJ_SENSOR, "ft_torque");
    const int geom = mj_name2id(m, mjOBJ_GEOM, "link");
    if (site_ < 0 || force_ < 0 || torque_ < 0 || geom < 0 || m->geom_type[geom] != mjGEOM_BOX) {
      throw core::ModelError("the F/T link model needs a site 'ft', sensors 'ft_force' and 'ft_torque' and a box geom 'link'");
    }
    body_ = m->site_bodyid[site_];
    mj_forward(m, data_.get());
    const mjData* d = data_.get();
    site_p_ = Eigen::Map<const Vector3d>(d->site_xpos + 3 * site_);
    site_R_ = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site_);
    const Matrix3d geom_R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * geom);
    const Matrix3d rel = site_R_.transpose() * geom_R;
    if (!rel.cwiseAbs().isApprox(Matrix3d::Identity(), 1e-9)) {
      throw core::ModelError("the link's box is not aligned with the sensor frame's axes");
    }
    box_.centre = site_R_.transpose() * (Eigen::Map<const Vector3d>(d->geom_xpos + 3 * geom) - site_p_);
    box_.half = Eigen::Map<const Vector3d>(m->geom_size + 3 * geom);
    com_ = site_R_.transpose() * (Eigen::Map<const Vector3d>(d->xipos + 3 * body_) - site_p_);
    weight_ = site_R_.transpose() * (m->body_mass[body_] * Eigen::Map<const Vector3d>(m->opt.gravity));
  }

  // MuJoCo's sensor readings, with or without the contact force applied at p_c.
  Wrench read(bool contact) const {
    mjModel* m = model_.get();
    mjData* d = data_.get();
    mju_zero(d->xfrc_applied, 6 * m->nbody);
    if (contact) {
      // xfrc_applied acts at the body's centre of mass: the force, and its moment moved there.
      const Vector3d f = site_R_ * f_c_, p = site_p_ + site_R_ * p_c_;
      const Vector3d com = Eigen::Map<const Vector3d>(d->xipos + 3 * body_);
      const Vector3d t = (p - com).cross(f);
      for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * body_ + i] = f[i], d->xfrc_applied[6 * body_ + 3 + i] = t[i];
    }
    mj_forward(m, d);
    return {Eigen::Map<const Vector3d>(d->sensordata + m->sensor_adr[force_]),
            Eigen::Map<const Vector3d>(d->sensordata + m->sensor_adr[torque_])};
  }

  // Every reading of the run: noisy wrench (tared, exercise convention), its estimate, the error,
  // the estimate from the mean wrench so far, the line of action drawn; and the (noisy) tare.
  struct Readings {
    Samples samples;
    Wrench tare{Vector3d::Zero(), Vector3d::Zero()};
  };
  Readings readings(const Run& run) const {
    std::mt19937_64 rng(seed_);
    std::normal_distribution<double> N(0.0, 1.0);
    const auto noisy = [&](const Wrench& w) {
      Wrench x = w;
      if (noise_ > 0) {
        for (int i = 0; i < 3; ++i) x.f[i] += noise_ * N(rng);
        for (int i = 0; i < 3; ++i) x.mu[i] += noise_ * N(rng);
      }
      return x;
    };
    const Wrench clean_tare = read(false), clean = read(true);
    Wrench tare{Vector3d::Zero(), Vector3d::Zero()};
    for (int k = 0; k < tare_n_; ++k) {
      const Wrench w = noisy(clean_tare);
      tare.f += w.f / tare_n_;
      tare.mu += w.mu / tare_n_;
    }
    Samples S(kColumns);
    Vector3d sum_f = Vector3d::Zero(), sum_mu = Vector3d::Zero();
    for (size_t k = 0; k < run.log().rows(); ++k) {
      const Wrench w = noisy(clean) - tare;
      const Vector3d f = -w.f, mu = -w.mu;
      sum_f += f;
      sum_mu += mu;
      const Estimate e = estimate(box_, f, mu, face_, tol_);
      const Estimate mean = estimate(box_, sum_f / (k + 1), sum_mu / (k + 1), face_, tol_);
      const Vector3d u = f.normalized();
      const Vector3d W_p = site_p_ + site_R_ * e.p, W_o = site_p_ + site_R_ * (e.r_min - 0.8 * u), W_u = site_R_ * u;
      const double vals[kColumns] = {f[0],   f[1],   f[2],   mu[0],  mu[1],  mu[2],  W_p[0], W_p[1], W_p[2],
                                     (e.p - p_c_).norm(), (mean.p - p_c_).norm(), W_o[0], W_o[1], W_o[2],
                                     W_u[0], W_u[1], W_u[2],
                                     sum_f[0] / (k + 1), sum_f[1] / (k + 1), sum_f[2] / (k + 1),
                                     sum_mu[0] / (k + 1), sum_mu[1] / (k + 1), sum_mu[2] / (k + 1)};
      for (int c = 0; c < kColumns; ++c) S[c].push_back(vals[c]);
    }
    return {std::move(S), tare};
  }

  // ||d p / d(f, mu)||_F of the estimator at (f, mu), by central differences: sigma times it is the
  // RMS error of one reading's estimate to first order.
  double estimatorSensitivity(const Vector3d& f, const Vector3d& mu) const {
    const double h = 1e-6;
    double sq = 0;
    for (int i = 0; i < 6; ++i) {
      Vector3d fp = f, fm = f, mp = mu, mm = mu;
      (i < 3 ? fp[i] : mp[i - 3]) += h;
      (i < 3 ? fm[i] : mm[i - 3]) -= h;
      const Vector3d d = (estimate(box_, fp, mp, face_, tol_).p - estimate(box_, fm, mm, face_, tol_).p) / (2 * h);
      sq += d.squaredNorm();
    }
    return std::sqrt(sq);
  }

  // The error against the noise level: the RMS of 400 noisy estimates and the first-order prediction.
  PlotRequest sweepPlot() const {
    const Vector3d f = f_c_, mu = p_c_.cross(f_c_);
    const double top = noise_ > 0 ? 2 * noise_ : 0.05;
    std::mt19937_64 rng(seed_ + 1);
    std::normal_distribution<double> N(0.0, 1.0);
    std::vector<double> sigma, rms, predicted;
    const double sensitivity = estimatorSensitivity(f, mu);
    for (int j = 0; j <= 10; ++j) {
      const double s = top * j / 10;
      double sq = 0;
      const int n = 400;
      for (int k = 0; k < n; ++k) {
        Vector3d fn = f, mn = mu;
        for (int i = 0; i < 3; ++i) fn[i] += s * N(rng), mn[i] += s * N(rng);
        sq += (estimate(box_, fn, mn, face_, tol_).p - p_c_).squaredNorm();
      }
      sigma.push_back(s);
      rms.push_back(std::sqrt(sq / n));
      predicted.push_back(s * sensitivity);
    }
    PlotRequest p{"error_vs_noise.png", "Contact point error against sensor noise (400 readings per level)",
                  "RMS |p_c,est - p_c| [m]", {}, "noise std [N, N m]"};
    p.series = {{"simulated readings", "", kMeasured, 0, false, sigma, rms},
                {"first order: sigma ||dp/dw||_F", "", kClosedForm, 1, false, sigma, predicted}};
    return p;
  }

  Vector3d f_c_ = Vector3d::Zero(), p_c_ = Vector3d::Zero();
  std::string face_ = "+y";
  double noise_ = 0, tol_ = 1e-6;
  unsigned long seed_ = 1;
  int tare_n_ = 500;
  core::ModelPtr model_;
  core::DataPtr data_;
  int site_ = -1, force_ = -1, torque_ = -1, body_ = -1;
  Vector3d site_p_ = Vector3d::Zero();
  Matrix3d site_R_ = Matrix3d::Identity();
  LinkBox box_;
  Vector3d com_ = Vector3d::Zero(), weight_ = Vector3d::Zero();
};

class FtContact final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"ft_contact", "003 ex. 1", "link with a F/T sensor at its proximal end", "models/ft_link.xml", "plant",
            "A contact force on a face of a link (L = 1 m, D = 0.2 m) with a force/torque sensor at its\n"
            "proximal end: MuJoCo's sensor readings, the link's weight removed by a tare, turned into the\n"
            "exercise's convention (f_s = f_c, mu_s = p_c x f_c); the contact point recovered as the point of\n"
            "the line of action r_min + lambda f on the chosen face (face=auto: the face where f pushes in).\n"
            "The sensor is read at every dt while the force acts, with Gaussian noise of std 'noise'.",
            2.0, 1e-3, {}, {}};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::vector("contact_force", {1, 2, 1}, "N", "contact force f_c, sensor frame"),
        ParamSpec::vector("contact_point", {0.05, 0.1, 0.6}, "m", "contact point p_c on the link's surface, sensor frame"),
        ParamSpec::choice("face", "+y", {"+y", "-y", "+x", "-x", "+z", "-z", "auto"},
                          "face the contact is known to be on (+y: y = D/2, the upper side), or auto (where f pushes in)"),
        ParamSpec::number("noise", 0, "N, N m", "standard deviation of the Gaussian noise on each wrench component").nonNegative(),
        ParamSpec::number("seed", 1, "", "seed of the noise generator").nonNegative(),
        ParamSpec::number("tare_samples", 500, "", "readings without contact averaged for the tare").positive(),
        ParamSpec::number("bounds_tol", 1e-6, "m", "how far outside a face's bounds a point may lie and still count").nonNegative(),
        ParamSpec::number("g0", 9.81, "m/s^2", "gravity on the link (its weight, removed by the tare)").nonNegative(),
    };
  }

  Plan plan(const Setup& s) const override { return planWith<FtContactAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeFtContact() { return std::make_unique<FtContact>(); }

}  // namespace robosim::scenarios
