#include "flag_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "ggk/bases/diffusion_wavelet_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/core/error.h"
#include "ggk/core/mdp.h"

namespace ggk::cli {
bool ParseNumber(const std::string& text, double& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size() &&
         std::isfinite(value);
}

std::vector<int> ParseDimensions(const std::string& flag, const std::string& text, int count,
                                 int min, int max) {
  std::vector<int> out;
  std::size_t start = 0;
  bool ok = true;
  while (ok) {
    const std::size_t x = text.find('x', start);
    const std::string part = text.substr(start, x == std::string::npos ? x : x - start);
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    ok = !part.empty() && ec == std::errc() && end == part.data() + part.size() && value >= min &&
         value <= max;
    out.push_back(value);
    if (x == std::string::npos) break;
    start = x + 1;
  }
  if (!ok || static_cast<int>(out.size()) != count) {
    std::string form = "N";
    for (int i = 1; i < count; ++i) form += "xN";
    throw InvalidArgument(
        fmt::format("{} '{}' is not {} ({} whole number{} from {} to {}, joined by 'x')", flag,
                    Printable(text), form, count, count == 1 ? "" : "s", min, max));
  }
  return out;
}

std::pair<int, int> ParseWidthByHeight(const std::string& flag, const std::string& text, int min,
                                       int max) {
  try {
    const std::vector<int> d = ParseDimensions(flag, text, 2, min, max);
    return {d[0], d[1]};
  } catch (const InvalidArgument&) {
    throw InvalidArgument(fmt::format(
        "{} '{}' is not WIDTHxHEIGHT with both whole numbers from {} to {} (e.g. 30x20)", flag,
        Printable(text), min, max));
  }
}

CLI::Validator IntegerIn(std::int64_t min, std::int64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        std::int64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec == std::errc::invalid_argument || end != text.data() + text.size()) {
          return fmt::format("'{}' is not an integer", Printable(text, 40));
        }
        if (ec == std::errc::result_out_of_range || value < min || value > max)
          return fmt::format("{} is outside the range {} to {}", Printable(text, 40), min, max);
        return "";
      },
      fmt::format("INT in [{}, {}]", min, max));
}

// A finite number, then the rule, whose text is the message.
CLI::Validator Rule(const NumberRule& rule) {
  return CLI::Validator(
      [rule](std::string& text) -> std::string {
        double value = 0.0;
        if (!ParseNumber(text, value))
          return fmt::format("must be a finite number, not '{}'", Printable(text, 40));
        if (!rule.Holds(value))
          return fmt::format("must be {}, not {}", rule.Text(), Printable(text, 40));
        return "";
      },
      "NUMBER " + rule.Text());
}

// The plain ranges are rules too: one implementation of the check and of its wording.
CLI::Validator AtLeast(double min) { return Rule({min, std::numeric_limits<double>::infinity()}); }

CLI::Validator Positive() { return Rule({0.0, std::numeric_limits<double>::infinity(), true}); }

CLI::Validator Between(double min, double max) { return Rule({min, max}); }

CLI::Validator BasisChoice() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        for (const char* name : {"ggk", "ggk-copy", "ogk", "gle", "dw", "tabular"}) {
          if (text == name) return "";
        }
        if (!PeerBasisSpec::IsPeerSpec(text)) {
          return fmt::format(
              "'{}' must be ggk, ggk-copy, ogk, gle, dw, tabular, fourier, poly, tiles or "
              "rbf-grid (with :KEY=VALUE,... parameters for the last four)",
              Printable(text, 40));
        }
        try {
          PeerBasisSpec::Parse(text);
        } catch (const InvalidArgument& e) {
          return e.what();
        }
        return "";
      },
      "BASIS");
}

std::set<std::string> GivenOptions(const CLI::App& command) {
  std::set<std::string> given;
  for (const CLI::Option* option : command.get_options()) {
    if (option->count() > 0) given.insert(option->get_name());
  }
  return given;
}

void RefuseOptionsNotFor(const std::string& basis, const std::set<std::string>& given) {
  struct Family {
    std::vector<std::string> bases;
    std::vector<std::string> options;
    const char* names;
  };
  static const std::vector<Family> kFamilies = {
      {{"ogk", "ggk", "ggk-copy"},
       {"--sigma", "--support", "--center-strategy", "--centers"},
       "ogk, ggk and ggk-copy"},
      {{"gle"}, {"--normalized"}, "gle"},
      {{"dw"}, {"--levels", "--precision", "--dw-order", "--dw-construction"}, "dw"},
      {{"ogk", "ggk", "ggk-copy", "gle", "dw", "tabular"},
       {"--kernels"},
       "ogk, ggk, ggk-copy, gle and dw (a peer basis' size is in its spec: fourier:order=5)"},
  };
  // A peer basis is named by its family before the ':' of its parameters.
  const std::string family_name = basis.substr(0, basis.find(':'));
  for (const Family& family : kFamilies) {
    if (std::find(family.bases.begin(), family.bases.end(), family_name) != family.bases.end())
      continue;
    for (const std::string& option : family.options) {
      if (given.contains(option)) {
        throw InvalidArgument(fmt::format("{} applies to {}, not to --basis {}", option,
                                          family.names, Printable(basis, 20)));
      }
    }
  }
}

CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t& seed, const std::string& description) {
  const CLI::Validator exact(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || text[0] == '-' || text[0] == '+' || ec == std::errc::invalid_argument ||
            end != text.data() + text.size()) {
          return fmt::format("'{}' is not a decimal integer 0 to 18446744073709551615",
                             Printable(text, 40));
        }
        if (ec == std::errc::result_out_of_range)
          return fmt::format("{} is above 18446744073709551615", Printable(text, 40));
        return "";
      },
      "UINT64");
  return command->add_option("--seed", seed, description)->capture_default_str()->check(exact);
}

CLI::Option* AddGammaOption(CLI::App* command, double& gamma) {
  return command->add_option("--gamma", gamma, "Discount factor, 0 <= gamma < 1")
      ->capture_default_str()
      ->check(Rule(kDiscountRule));
}

CLI::Option* AddDwConstructionOption(CLI::App* command, std::string& construction) {
  return command
      ->add_option("--dw-construction", construction,
                   "DW: qr-tree (the authors' tree, dense) or spectral (ggk's sparse construction "
                   "of the same spaces, coarse levels only, global-first; docs/notation.md)")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kDiffusionWaveletConstructionNames)));
}

}  // namespace ggk::cli
