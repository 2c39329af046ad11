#pragma once
// Validators shared by the subcommands' flags: exact integers, half-open ranges, seeds; every one
// names the rule it enforces in its message.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ggk/core/number_rule.h"

namespace ggk::cli {

/// An integer literal (digits, optional leading '-') in [min, max]; refuses 1.5, 1e3 and
/// out-of-range values instead of letting them wrap or truncate.
CLI::Validator IntegerIn(std::int64_t min, std::int64_t max);

/// A finite number x >= min; refusals read "must be at least MIN, not X" (never the type's
/// limits, which CLI11's PositiveNumber printed with 309 digits).
CLI::Validator AtLeast(double min);

/// A finite number x > 0: "must be greater than 0, not X".
CLI::Validator Positive();

/// A finite number with min <= x <= max: "must be from MIN to MAX, not X".
CLI::Validator Between(double min, double max);

/// Whether `text` is exactly one finite number (no spaces, no trailing characters); it goes to
/// `value`. The parsing behind Rule and the flags that take more than a number (--margin 25%).
bool ParseNumber(const std::string& text, double& value);

/// A setting's one rule (NumberRule: the library's Validate and the config's key read the same
/// constant): "must be RULE, not X".
CLI::Validator Rule(const NumberRule& rule);

/// --basis: ggk, ggk-copy, ogk, gle, dw, tabular, or a peer spec that PeerBasisSpec::Parse
/// reads ("fourier:order=5"); refusals name the rule the spec broke.
CLI::Validator BasisChoice();

/// The options of `command` given on its command line, by their long names ("--sigma").
std::set<std::string> GivenOptions(const CLI::App& command);

/// Refuses, by name, a given option that does not apply to `--basis BASIS`: --sigma, --support,
/// --center-strategy and --centers belong to ogk, ggk and ggk-copy; --normalized to gle;
/// --levels, --precision, --dw-order and --dw-construction to dw; --kernels to every family but
/// the peer bases (whose size is in their spec).
/// \throws InvalidArgument "--sigma applies to ogk, ggk and ggk-copy, not to --basis gle".
void RefuseOptionsNotFor(const std::string& basis, const std::set<std::string>& given);

/// Adds `--seed` (a decimal integer 0 .. 2^64-1, exactly; -1, 2^64 and 1e23 are refused).
CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t& seed, const std::string& description);

/// "WIDTHxHEIGHT" with both whole numbers in [min, max], e.g. 30x20; the flag's value otherwise
/// gets a one-line InvalidArgument naming `flag`, the value and the rule.
std::pair<int, int> ParseWidthByHeight(const std::string& flag, const std::string& text, int min,
                                       int max);

/// "N1xN2x...": exactly `count` whole numbers in [min, max] joined by 'x' (500x500, 20x20x20x20);
/// otherwise a one-line InvalidArgument naming `flag`, the value and the rule.
std::vector<int> ParseDimensions(const std::string& flag, const std::string& text, int count,
                                 int min, int max);

/// Adds `--gamma` (0 <= gamma < 1, default 0.9 shown).
CLI::Option* AddGammaOption(CLI::App* command, double& gamma);

/// Adds `--dw-construction` (qr-tree or spectral, default shown).
CLI::Option* AddDwConstructionOption(CLI::App* command, std::string& construction);

}  // namespace ggk::cli
