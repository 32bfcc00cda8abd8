#pragma once
/// The Markdown reports' one table writer: a header row, its rule and the rows, pipes escaped.

#include <string>
#include <vector>

namespace repose {

/// `align` per column: 'l' or 'r' (missing columns: left).
std::string MarkdownTable(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                          const std::string& align = "");

}  // namespace repose
