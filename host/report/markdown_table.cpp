#include "report/markdown_table.h"

namespace repose {

namespace {

std::string Cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string Row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) {
    line += ' ';
    line += Cell(c);
    line += " |";
  }
  line += '\n';
  return line;
}

}  // namespace

std::string MarkdownTable(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                          const std::string& align) {
  std::string md = Row(header) + "|";
  for (std::size_t i = 0; i < header.size(); ++i) md += i < align.size() && align[i] == 'r' ? " ---: |" : " --- |";
  md += "\n";
  for (const auto& row : rows) md += Row(row);
  return md;
}

}  // namespace repose
