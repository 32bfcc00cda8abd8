#pragma once
/// The rows of the paper's Table 3 and of our sweep, and table3.csv, their file form:
///   d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition[,alpha_fit_deg,excluded_grains,wall_s,
///   bulk_density_kg_m3,fill_height_m,fill_mass_kg,pile_top_height_m,pile_footprint_diameter_m,stray_share,
///   alpha_top_deg]
/// The paper's table has the first six columns; the sweep writes all sixteen (the last seven are the
/// run's other measurements, docs/repose-test.md, empty for a run without them).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace repose {

/// One run: one d and one repetition (the sweep's repetition is the fill seed).
struct Table3Row {
  double dMm = 0.0;                           ///< centre distance of the grain's spheres (unit: mm)
  double dOverDmax = 0.0;                     ///< d / (2 x sphere radius) (unit: 1)
  double alphaXDeg = 0.0;                     ///< paper eq. 4 (unit: deg)
  double alphaZDeg = 0.0;                     ///< paper eq. 5 (unit: deg)
  double alphaMeanDeg = 0.0;                  ///< their mean (unit: deg)
  std::int64_t repetition = 0;                ///< the seed, for our runs
  std::optional<double> alphaFitDeg;          ///< fitted surface line (unit: deg); ours only
  std::optional<std::int64_t> excludedGrains; ///< strays left out of the pile; ours only
  std::optional<double> wallSeconds;          ///< stepping time of the run (unit: s); ours only
  std::optional<double> bulkDensity;          ///< the fill's poured bulk density (unit: kg/m^3); ours only
  std::optional<double> fillHeight;           ///< (unit: m); ours only
  std::optional<double> fillMass;             ///< (unit: kg); ours only
  std::optional<double> pileTopHeight;        ///< (unit: m); ours only
  std::optional<double> footprintDiameter;    ///< (unit: m); ours only
  std::optional<double> strayShare;           ///< excluded grains over all grains (unit: 1); ours only
  std::optional<double> alphaTopDeg;          ///< the angle with the height to the top of the highest grain (unit: deg); ours only
};

/// The two readings of a pile's angle the sweep tabulates: the paper's rule (the heights from the
/// sphere centres, alphaMeanDeg) and the height to the top of the highest grain (alphaTopDeg).
enum class EAngleReading { Centre, TopOfGrain };

/// The row's angle by `reading` (unit: deg); empty for a top-of-grain reading the run does not have.
inline std::optional<double> AngleOf(const Table3Row& row, EAngleReading reading) {
  return reading == EAngleReading::Centre ? std::optional<double>(row.alphaMeanDeg) : row.alphaTopDeg;
}

/// The sixteen columns of the sweep's table3.csv.
inline constexpr std::string_view cTable3Header =
    "d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition,alpha_fit_deg,excluded_grains,wall_s,"
    "bulk_density_kg_m3,fill_height_m,fill_mass_kg,pile_top_height_m,pile_footprint_diameter_m,stray_share,"
    "alpha_top_deg";

/// table3.csv text of `rows` in their order, with the header line; empty optionals are empty fields.
/// Without `dAxis` (a scene of its own grain, which has no d) d_mm and d_over_dmax are empty too.
std::string Table3CsvText(const std::vector<Table3Row>& rows, bool dAxis = true);

/// Parses a Table 3 CSV with at least the first six columns, named as in the header above (in that
/// order; the optional ones may follow, any leading number of them). `sourceName` prefixes errors. Throws InputError.
/// With `dAxis` every row has d_mm and d_over_dmax; without it (a scene of its own grain) both are
/// empty in every row and read as 0; a table of the other kind is an error that says so.
std::vector<Table3Row> ParseTable3Csv(std::string_view text, std::string_view sourceName, bool dAxis = true);

/// Sorts by d, then repetition: the order of the paper's table.
void SortTable3Rows(std::vector<Table3Row>& rows);

}  // namespace repose
