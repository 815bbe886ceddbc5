// Shared statistics and defaults of the two bubbling-bed scenes (see bubbling_common.hpp).
#include "bubbling_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ktgf::harness::run::bubbling {

namespace {
constexpr double kSolidsFractionOfBed = 0.95;  // benchmarks/openfoam/postprocess.py BED_FRACTION
}

void add_shared_defaults(json& d) {
  d["g"] = 9.80665;
  d["bed_level_alpha"] = 0.1;
}

double number(const json& cfg, const std::string& key, double lo, double hi, bool lo_open) {
  const json& j = cfg.at(key);
  if (!j.is_number()) throw Error(fmt::format("{}: must be a number", key));
  const double v = j.get<double>();
  if (!std::isfinite(v) || !(lo_open ? v > lo : v >= lo) || !(v <= hi))
    throw Error(fmt::format("{}: must be in {}{}, {}], got {}", key, lo_open ? "(" : "[", lo, hi, v));
  return v;
}

int integer(const json& cfg, const std::string& key, int lo) {
  const json& j = cfg.at(key);
  if (!j.is_number()) throw Error(fmt::format("{}: must be a number", key));
  const double v = j.get<double>();
  if (v != std::floor(v) || v < lo || v > 1e8) throw Error(fmt::format("{}: must be an integer >= {}, got {}", key, lo, v));
  return int(v);
}

json stats_json(const SeriesStats& x) {
  return {{"mean", x.mean},
          {"std", x.std_dev},
          {"std_dev", x.std_dev},
          {"uncertainty", x.uncertainty()},
          {"uncertainty_of_mean", x.uncertainty()},
          {"samples", x.n},
          {"n_effective", x.n_effective},
          {"tau_int_samples", x.tau_int}};
}

double bed_height(std::span<const double> row, double dy, double level) {
  const auto ny = int(row.size());
  for (int j = ny; j-- > 0;) {
    const double a = row[std::size_t(j)];
    if (a >= level) {
      if (j + 1 == ny) return ny * dy;
      const double an = row[std::size_t(j) + 1];
      return (j + 0.5 + (a - level) / (a - an)) * dy;
    }
  }
  return 0.0;
}

double bed_height_solids_fraction(std::span<const double> row, double dy, double fraction) {
  double total = 0;
  for (double a : row) total += a;
  if (!(total > 0)) return 0.0;
  const double target = fraction * total;
  double acc = 0;
  for (std::size_t j = 0; j < row.size(); ++j) {
    if (row[j] > 0 && acc + row[j] >= target) return (double(j) + (target - acc) / row[j]) * dy;
    acc += row[j];
  }
  return double(row.size()) * dy;
}

double weight_between_taps(std::span<const double> row, double dy, double rho_s, double rho_g, double g) {
  const std::size_t ny = row.size();
  double a = 0.5 * (row[0] + row[ny - 1]);
  for (std::size_t j = 1; j + 1 < ny; ++j) a += row[j];
  return (rho_s - rho_g) * g * a * dy + rho_g * g * double(ny - 1) * dy;
}

BedStatistics::BedStatistics(int nx, int ny, double dx, double dy, double level, std::vector<double> probes)
    : nx_(nx), ny_(ny), dx_(dx), dy_(dy), level_(level), probes_(std::move(probes)) {
  const auto nc = std::size_t(nx) * std::size_t(ny);
  for (auto* v : {&am_, &aq_, &sw_, &swt_, &swu_, &swv_, &swu2_, &swv2_}) v->assign(nc, 0.0);
}

std::vector<double> BedStatistics::row_means(std::span<const double> alpha) const {
  std::vector<double> r(std::size_t(ny_), 0.0);
  for (int j = 0; j < ny_; ++j) {
    double s = 0;
    for (int i = 0; i < nx_; ++i) s += alpha[std::size_t(i + nx_ * j)];
    r[std::size_t(j)] = s / nx_;
  }
  return r;
}

double BedStatistics::height_of(std::span<const double> alpha) const {
  return bed_height(row_means(alpha), dy_, level_);
}

double BedStatistics::height_solids_fraction_of(std::span<const double> alpha) const {
  return bed_height_solids_fraction(row_means(alpha), dy_, kSolidsFractionOfBed);
}

double BedStatistics::theta_of(const BedSample& s) {
  double a = 0, b = 0;
  for (std::size_t k = 0; k < s.w.size(); ++k) a += s.w[k] * s.theta[k], b += s.w[k];
  return b > 0 ? a / b : 0.0;
}

void BedStatistics::add(double, const BedSample& s) {
  dps_.push_back(s.dp);
  ws_.push_back(s.weight);
  const std::vector<double> rows = row_means(s.alpha);
  hs_.push_back(bed_height(rows, dy_, level_));
  h95_.push_back(bed_height_solids_fraction(rows, dy_, kSolidsFractionOfBed));
  ths_.push_back(theta_of(s));
  for (std::size_t k = 0; k < am_.size(); ++k) {
    const double a = s.alpha[k], w = s.w[k];
    am_[k] += a, aq_[k] += a * a;
    if (w > 0) {
      sw_[k] += w, swt_[k] += w * s.theta[k];
      swu_[k] += w * s.u[k], swv_[k] += w * s.v[k];
      swu2_[k] += w * s.u[k] * s.u[k], swv2_[k] += w * s.v[k] * s.v[k];
    }
  }
  ++n_;
}

void BedStatistics::write(json& results, double sample_dt) const {
  const std::size_t nc = am_.size();
  const double inv = n_ ? 1.0 / double(n_) : 0.0;
  std::vector<double> mean(nc), rms(nc), th(nc, 0.0), st(nc, 0.0);
  for (std::size_t k = 0; k < nc; ++k) {
    mean[k] = am_[k] * inv;
    rms[k] = std::sqrt(std::max(aq_[k] * inv - mean[k] * mean[k], 0.0));
    if (sw_[k] > 0) {
      th[k] = swt_[k] / sw_[k];
      const double mu = swu_[k] / sw_[k], mv = swv_[k] / sw_[k];
      st[k] = (std::max(swu2_[k] / sw_[k] - mu * mu, 0.0) + std::max(swv2_[k] / sw_[k] - mv * mv, 0.0)) / 3;
    }
  }
  const std::vector<double> row_mean = row_means(mean);
  const double h_mean = bed_height(row_mean, dy_, level_);
  json prof = json::array();
  for (int j = 0; j < ny_; ++j) {
    double r = 0, t = 0, s = 0, w = 0;
    for (int i = 0; i < nx_; ++i) {
      const auto k = std::size_t(i + nx_ * j);
      r += rms[k], t += swt_[k], s += st[k] * sw_[k], w += sw_[k];
    }
    prof.push_back({{"y", (j + 0.5) * dy_},
                    {"alpha_s_mean", row_mean[std::size_t(j)]},
                    {"alpha_s_rms", r / nx_},
                    {"theta_mean", w > 0 ? t / w : 0.0},
                    {"theta_streaming", w > 0 ? s / w : 0.0}});
  }
  json lateral = json::array();
  for (double y : probes_) {
    const int j = std::clamp(int(y / dy_), 0, ny_ - 1);
    json row = json::array();
    for (int i = 0; i < nx_; ++i) {
      const auto k = std::size_t(i + nx_ * j);
      row.push_back({{"x", (i + 0.5) * dx_}, {"alpha_s_mean", mean[k]}, {"alpha_s_rms", rms[k]}});
    }
    lateral.push_back({{"y", (j + 0.5) * dy_}, {"profile", row}});
  }
  double rms_bed = 0, t_bed = 0, s_bed = 0, w_bed = 0;
  int n_bed = 0, j_top = 0;
  for (int j = 0; j < ny_ && (j + 0.5) * dy_ < h_mean; ++j, ++j_top)
    for (int i = 0; i < nx_; ++i) {
      const auto k = std::size_t(i + nx_ * j);
      rms_bed += rms[k], t_bed += swt_[k], s_bed += st[k] * sw_[k], w_bed += sw_[k];
      ++n_bed;
    }
  // per column over the bed rows: time-mean alpha_s, and the solids-weighted mean vertical solids
  // velocity sum(w v) / sum(w) (the column's solids circulation: > 0 rising, < 0 descending)
  json lat_bed = json::array();
  for (int i = 0; i < nx_; ++i) {
    double m = 0, wv = 0, w = 0;
    for (int j = 0; j < std::max(j_top, 1); ++j) {
      const auto k = std::size_t(i + nx_ * j);
      m += mean[k], wv += swv_[k], w += sw_[k];
    }
    lat_bed.push_back({{"x", (i + 0.5) * dx_},
                       {"alpha_s_mean", m / std::max(j_top, 1)},
                       {"v_s_solids_weighted", w > 0 ? wv / w : 0.0}});
  }
  const SeriesStats sdp = dp_stats();
  results["sample_dt_s"] = sample_dt;
  results["samples"] = n_;
  results["pressure_drop"] = stats_json(sdp);
  results["pressure_drop"]["dominant_frequency_hz"] = dominant_frequency(dps_, sample_dt);
  results["pressure_drop"]["frequency_resolution_hz"] = n_ ? 1.0 / (double(n_) * sample_dt) : 0.0;
  results["weight_per_area"] = stats_json(weight_stats());
  results["dp_over_weight"] = sdp.mean / weight_stats().mean;
  results["bed_height"] = stats_json(height_stats());
  results["bed_height"]["level_alpha_s"] = level_;
  results["bed_height_solids_fraction"] = stats_json(summarize(h95_, 0));
  results["bed_height_solids_fraction"]["fraction_of_solids"] = kSolidsFractionOfBed;
  results["bed_height_of_mean_profile"] = h_mean;
  results["alpha_s_rms_in_bed"] = n_bed ? rms_bed / n_bed : 0.0;
  results["theta_mean_in_bed"] = w_bed > 0 ? t_bed / w_bed : 0.0;
  results["theta_streaming_in_bed"] = w_bed > 0 ? s_bed / w_bed : 0.0;
  results["theta_solids_weighted"] = stats_json(summarize(ths_, 0));
  results["profile_vs_height"] = prof;
  results["lateral_profiles"] = lateral;
  results["lateral_profile_bed"] = lat_bed;
  results["definitions"] = {
      {"pressure_drop", "width-mean pressure of the bottom cell row minus the top row, every sample_dt"},
      {"bed_height", fmt::format("highest y where the width-mean alpha_s crosses {} going up, linear between row "
                                 "centres; the bed = cells below the mean-profile bed height", level_)},
      {"bed_height_solids_fraction", fmt::format("height below which {} of the width-mean solids volume lies "
                                                 "(solids uniform within a row; the OpenFOAM peer's definition)",
                                                 kSolidsFractionOfBed)},
      {"theta_mean_in_bed", "within-cell granular temperature, solids-fraction weighted over the bed cells and the "
                            "samples (TFM: kinetic theta; CFD-DEM: particle-velocity variance about the cell mean / 3)"},
      {"theta_streaming_in_bed", "per cell the solids-weighted time variance of the cell-mean solids velocity, "
                                 "(var u + var v) / 3, averaged over the bed with the cell's solids weight"},
      {"lateral_profile_bed", "per column over the bed rows: the time-mean alpha_s, and v_s_solids_weighted = "
                              "sum(w v_s) / sum(w) over rows and samples (w the solids weight; > 0 rising)"}};
}

}  // namespace ktgf::harness::run::bubbling
