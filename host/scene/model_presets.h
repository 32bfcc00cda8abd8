#pragma once
/// `--model NAME`: the [model] table of one code's choices, as --set overrides that the user's
/// own --set follow (and so win over).

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace repose {

/// The names --model takes.
std::vector<std::string> ModelPresetNames();

/// The overrides of preset `name` (one of ModelPresetNames()). Throws InputError for another name.
std::vector<std::string> ModelPresetOverrides(const std::string& name);

/// Adds --model NAME to `command`: once the command line is parsed, the preset's overrides go
/// before those in `ioOverrides` (so that --set wins).
void AddModelOption(CLI::App& command, std::string& outName, std::vector<std::string>& ioOverrides);

}  // namespace repose
