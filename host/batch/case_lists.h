#pragma once
/// The lists of the batch commands' command lines: --d (mm), --seeds, and the comma lists of others.

#include <cstdint>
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

/// "d0_s1", "d7.6_s2": a (d, seed) case's directory name.
std::string CaseDirName(double dMm, std::uint64_t seed);

/// "d = 7.6 mm, seed 2".
std::string DSeedLabel(double dMm, std::uint64_t seed);

/// "repose.d=0.0076": the override of a d given in mm (15 digits print 7.6 mm as 0.0076, the
/// value the scene validates).
std::string DOverride(double dMm);

/// "0,3.8,7.6".
std::string JoinNumbers(const std::vector<double>& values);
std::string JoinSeeds(const std::vector<std::uint64_t>& seeds);

}  // namespace repose
