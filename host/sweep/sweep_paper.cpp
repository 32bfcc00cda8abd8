// The paper's table. CMake embeds tests/data/paper_table3.csv as a raw string at configure time, so
// the test data file is the one source of truth for the tests and the program.

#include "sweep/sweep_paper.h"

#include "paper_table3_csv.h"  // generated: cPaperTable3Csv

namespace repose {

std::string_view PaperTable3Text() { return cPaperTable3Csv; }

const std::vector<Table3Row>& PaperTable3Rows() {
  static const std::vector<Table3Row> rows = [] {
    std::vector<Table3Row> parsed = ParseTable3Csv(cPaperTable3Csv, "paper_table3.csv");
    for (Table3Row& row : parsed) row.dOverDmax = row.dMm / cPaperDmaxMm;
    return parsed;
  }();
  return rows;
}

}  // namespace repose
