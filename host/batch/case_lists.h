#pragma once
/// The lists of the batch commands' command lines: --d (mm), --seeds, and the comma lists of others.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace repose {

/// Splits "a,b,c" at the commas, each item trimmed of blanks. An empty item is an InputError naming
/// `option` and showing `example`.
std::vector<std::string> SplitCommaList(const std::string& text, const std::string& option, const char* example);

/// Parses one finite number; `what` follows "not a number" in the InputError (" of mm", or "").
double ParseFiniteNumber(const std::string& item, const std::string& option, const char* what);

/// Parses "0,1,7.6" (unit: mm): comma-separated, each >= 0; sorted, duplicates dropped.
/// `option` names the option in errors. Throws InputError.
std::vector<double> ParseDListMm(const std::string& text, const std::string& option);

/// Parses "1,2,3": comma-separated non-negative integers; sorted, duplicates dropped. Throws InputError.
std::vector<std::uint64_t> ParseSeedList(const std::string& text, const std::string& option);

/// Parses "0.1,0.25": comma-separated positive numbers, in the order given. Throws InputError.
std::vector<double> ParseNumberList(const std::string& text, const std::string& option);

/// A batch's case group: a d of the paper's two-sphere grain (unit: mm), or empty for a scene of
/// its own grain ([repose.grain]), which has no d axis, so its seeds are its one group.
using CaseGroup = std::optional<double>;

/// "d0_s1", "d7.6_s2": a (d, seed) case's directory name; "grain_s1" for the scene's own grain.
std::string CaseDirName(CaseGroup dMm, std::uint64_t seed);

/// "d = 7.6 mm, seed 2"; "own grain, seed 2".
std::string DSeedLabel(CaseGroup dMm, std::uint64_t seed);

/// "repose.d=0.0076": the override of a d given in mm (15 digits print 7.6 mm as 0.0076, the
/// value the scene validates).
std::string DOverride(double dMm);

/// The case group's own overrides: its d's, or none for the scene's own grain.
std::vector<std::string> GroupOverrides(CaseGroup dMm);

/// The groups of a batch: each d of `dMm`, or the one group of a scene of its own grain. A --d
/// given with such a scene (`dGiven`) is an InputError naming the conflict; `sceneName` names the scene.
std::vector<CaseGroup> CaseGroups(const std::vector<double>& dMm, bool dGiven, bool ownGrain, const std::string& sceneName);

/// "0,3.8,7.6".
std::string JoinNumbers(const std::vector<double>& values);
std::string JoinSeeds(const std::vector<std::uint64_t>& seeds);

}  // namespace repose
