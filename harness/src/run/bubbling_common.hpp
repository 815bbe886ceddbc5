// Shared by the two bubbling-bed scenes, cfd_dem_bubbling_bed (scene_cfd_dem_bubbling.cpp) and
// tfm_bubbling_bed (scene_tfm2d.cpp), so the TFM-vs-CFD-DEM comparison (issue 7,
// harness/comparisons/bubbling_tfm_vs_cfd_dem.json) compares the same measurement on both sides:
// the sampling defaults, the JSON number readers, and ONE set of statistics definitions.
//
// Definitions (both scenes, per sample every sample_dt after t_start_stats, cells of the TFM grid):
//  * pressure drop: width-mean pressure of the bottom cell row minus that of the top row; mean, std,
//    batch-means uncertainty, dominant frequency (periodogram peak, stats.hpp) of the same series.
//  * weight per area between the taps (the centres of the bottom and top rows): buoyant solids
//    (rho_s - rho_g) g int alpha_s dy + the gas column rho_g g (ny - 1) dy, from the row means.
//  * bed height: the highest y where the width-mean alpha_s crosses bed_level_alpha going up, linear
//    between row centres (the top row above the level: the column height); from each sample and
//    from the time-mean profile (bed_height_of_mean_profile). The bed = cells whose centre lies
//    below the mean-profile bed height.
//  * bed_height_solids_fraction (OpenFOAM peer's definition, benchmarks/openfoam/postprocess.py): the
//    height below which solids_fraction_of_bed (0.95) of the solids volume lies, the row's solids taken
//    uniform over the row [j dy, (j + 1) dy]; per sample.
//  * granular temperature, split as the issue asks:
//      within-cell (pseudo-thermal) theta: TFM the kinetic theta of the cell; DEM the mass-weighted
//      variance of the particle velocities about the cell mean /3 (cell-binned, same cell size);
//      theta_mean_in_bed = sum over bed cells and samples of w theta / sum of w, w = the solids
//      fraction of the cell (solids-mass weighting, so empty bubble cells do not count);
//      streaming (mesoscale) theta: per cell the w-weighted time variance of the cell-mean solids
//      velocity (x and y; the slab's z mean is ~0 and the TFM is 2D), (var u + var v) / 3, averaged
//      over the bed with the cell's summed w. Reported separately (theta_streaming_in_bed).
#pragma once
#include <span>
#include <string>
#include <vector>

#include "ktgf/harness/io.hpp"
#include "ktgf/harness/stats.hpp"

namespace ktgf::harness::run::bubbling {

/// The defaults both scenes take with the same value (g, bed_level_alpha), so neither repeats the other's.
void add_shared_defaults(json& d);

/// Number at `key`: finite, in (lo, hi] (or [lo, hi] when lo_open is false); a clear error naming it.
double number(const json& cfg, const std::string& key, double lo, double hi, bool lo_open = true);
/// Integer at `key`, >= lo and <= 1e8.
int integer(const json& cfg, const std::string& key, int lo);

/// {mean, std, std_dev, uncertainty, uncertainty_of_mean, samples, n_effective, tau_int_samples}.
json stats_json(const SeriesStats& x);

/// Bed height from row means (see above) [m].
double bed_height(std::span<const double> row_alpha, double dy, double level);
/// Height below which `fraction` of the solids volume of the row means lies (rows of height dy,
/// solids uniform within a row) [m]; 0 for an empty column.
double bed_height_solids_fraction(std::span<const double> row_alpha, double dy, double fraction);
/// Weight per area between the centres of the bottom and top rows [Pa].
double weight_between_taps(std::span<const double> row_alpha, double dy, double rho_s, double rho_g, double g);

/// One sample's per-cell fields (index i + nx j).
struct BedSample {
  std::span<const double> alpha;  ///< solids fraction (profiles, RMS, bed height)
  std::span<const double> w;      ///< solids weight of the velocity / theta data (a solids fraction); 0 = none
  std::span<const double> theta;  ///< within-cell granular temperature [m^2 s^-2]
  std::span<const double> u, v;   ///< cell-mean solids velocity [m s^-1]
  double dp = 0;                  ///< bottom-row minus top-row pressure [Pa]
  double weight = 0;              ///< weight per area between the taps [Pa]
};

class BedStatistics {
 public:
  BedStatistics(int nx, int ny, double dx, double dy, double level, std::vector<double> probes);
  /// Bed height and weight of `alpha` (per cell) for this sample.
  [[nodiscard]] double height_of(std::span<const double> alpha) const;
  /// The OpenFOAM peer's bed height (95 % of the solids below) of `alpha` (per cell) [m].
  [[nodiscard]] double height_solids_fraction_of(std::span<const double> alpha) const;
  [[nodiscard]] std::vector<double> row_means(std::span<const double> alpha) const;
  /// w-weighted within-cell theta over all cells of one sample (the series column).
  [[nodiscard]] static double theta_of(const BedSample& s);
  void add(double t, const BedSample& s);
  [[nodiscard]] std::size_t samples() const { return n_; }
  /// Writes pressure_drop, weight_per_area, bed_height, bed_height_solids_fraction, bed_height_of_mean_profile, profile_vs_height,
  /// lateral_profiles, lateral_profile_bed, alpha_s_rms_in_bed, theta_mean_in_bed,
  /// theta_streaming_in_bed, theta_solids_weighted (series stats), definitions.
  void write(json& results, double sample_dt) const;
  [[nodiscard]] SeriesStats dp_stats() const { return summarize(dps_, 0); }
  [[nodiscard]] SeriesStats weight_stats() const { return summarize(ws_, 0); }
  [[nodiscard]] SeriesStats height_stats() const { return summarize(hs_, 0); }

 private:
  int nx_, ny_;
  double dx_, dy_, level_;
  std::vector<double> probes_;
  std::size_t n_ = 0;
  std::vector<double> dps_, ws_, hs_, h95_, ths_;
  std::vector<double> am_, aq_, sw_, swt_, swu_, swv_, swu2_, swv2_;
};

}  // namespace ktgf::harness::run::bubbling
