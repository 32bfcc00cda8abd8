// table3.csv: written by the sweep, read for the paper's embedded table. The reader is strict
// (header names, column count, numbers that parse whole) because a silently misread row would
// shift the fit that tests the fitting code.

#include "sweep/sweep_table.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iterator>

#include "common/input_error.h"

namespace repose {

namespace {

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
    if (comma == std::string_view::npos) return fields;
    begin = comma + 1;
  }
}

std::string Where(std::string_view sourceName, std::size_t lineNumber) {
  return std::string(sourceName) + ":" + std::to_string(lineNumber);
}

double ParseNumber(std::string_view field, const std::string& where, std::string_view column) {
  const std::string text(field);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    throw InputError(where + ": " + std::string(column) + ": not a number, got \"" + text + "\"");
  }
  return value;
}

std::string Number(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string Table3CsvText(const std::vector<Table3Row>& rows, bool dAxis) {
  std::string text(cTable3Header);
  text += '\n';
  for (const Table3Row& row : rows) {
    // Angles to 0.001 deg as the paper prints them; d/d_max to 6 digits since 1/7.6 does not end.
    text += dAxis ? Number(row.dMm, "%.6g") + ',' + Number(row.dOverDmax, "%.6g") + ',' : std::string(",,");
    text += Number(row.alphaXDeg, "%.3f") + ',' +
            Number(row.alphaZDeg, "%.3f") + ',' + Number(row.alphaMeanDeg, "%.3f") + ',' +
            std::to_string(row.repetition) + ',';
    if (row.alphaFitDeg) text += Number(*row.alphaFitDeg, "%.3f");
    text += ',';
    if (row.excludedGrains) text += std::to_string(*row.excludedGrains);
    text += ',';
    if (row.wallSeconds) text += Number(*row.wallSeconds, "%.2f");
    // The other measurements: density to 0.1 kg/m^3, lengths to a micrometre, mass to a milligram.
    const auto add = [&text](const std::optional<double>& value, const char* format) {
      text += ',';
      if (value) text += Number(*value, format);
    };
    add(row.bulkDensity, "%.1f");
    add(row.fillHeight, "%.6f");
    add(row.fillMass, "%.6f");
    add(row.pileTopHeight, "%.6f");
    add(row.footprintDiameter, "%.6f");
    add(row.strayShare, "%.4f");
    add(row.alphaTopDeg, "%.3f");
    text += '\n';
  }
  return text;
}

std::vector<Table3Row> ParseTable3Csv(std::string_view text, std::string_view sourceName, bool dAxis) {
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    begin = end + 1;
  }
  if (lines.empty()) throw InputError(std::string(sourceName) + ": empty, expected a header line");

  const std::vector<std::string_view> header = SplitFields(lines[0]);
  const std::vector<std::string_view> expected = SplitFields(cTable3Header);
  if (header.size() < 6 || header.size() > expected.size() ||
      !std::equal(header.begin(), header.end(), expected.begin())) {
    throw InputError(Where(sourceName, 1) + ": header must be the first 6 or more columns of " +
                     std::string(cTable3Header) + ", got \"" + std::string(lines[0]) + "\"");
  }

  std::vector<Table3Row> rows;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    const std::string where = Where(sourceName, l + 1);
    const std::vector<std::string_view> fields = SplitFields(lines[l]);
    if (fields.size() != header.size()) {
      throw InputError(where + ": expected " + std::to_string(header.size()) + " fields, got " +
                       std::to_string(fields.size()));
    }
    Table3Row row;
    if (dAxis && (fields[0].empty() || fields[1].empty())) {
      throw InputError(where + ": d_mm and d_over_dmax are empty: a table of a scene's own grain, which has no d; "
                               "compare it with a sweep of an own grain");
    }
    if (!dAxis && (!fields[0].empty() || !fields[1].empty())) {
      throw InputError(where + ": d_mm is " + std::string(fields[0]) + ": a table of the paper's grain by d; a sweep of a "
                               "scene's own grain compares with another of its kind (d_mm and d_over_dmax empty)");
    }
    if (dAxis) {
      row.dMm = ParseNumber(fields[0], where, header[0]);
      row.dOverDmax = ParseNumber(fields[1], where, header[1]);
    }
    row.alphaXDeg = ParseNumber(fields[2], where, header[2]);
    row.alphaZDeg = ParseNumber(fields[3], where, header[3]);
    row.alphaMeanDeg = ParseNumber(fields[4], where, header[4]);
    row.repetition = static_cast<std::int64_t>(ParseNumber(fields[5], where, header[5]));
    // The optional columns may be empty (a run without the measure).
    if (fields.size() > 6 && !fields[6].empty()) row.alphaFitDeg = ParseNumber(fields[6], where, header[6]);
    if (fields.size() > 7 && !fields[7].empty()) {
      row.excludedGrains = static_cast<std::int64_t>(ParseNumber(fields[7], where, header[7]));
    }
    if (fields.size() > 8 && !fields[8].empty()) row.wallSeconds = ParseNumber(fields[8], where, header[8]);
    std::optional<double>* const others[] = {&row.bulkDensity,       &row.fillHeight, &row.fillMass,   &row.pileTopHeight,
                                             &row.footprintDiameter, &row.strayShare, &row.alphaTopDeg};
    for (std::size_t k = 0; k < std::size(others); ++k) {
      if (fields.size() > 9 + k && !fields[9 + k].empty()) *others[k] = ParseNumber(fields[9 + k], where, header[9 + k]);
    }
    rows.push_back(row);
  }
  return rows;
}

void SortTable3Rows(std::vector<Table3Row>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const Table3Row& a, const Table3Row& b) {
    return a.dMm != b.dMm ? a.dMm < b.dMm : a.repetition < b.repetition;
  });
}

}  // namespace repose
