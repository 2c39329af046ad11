#pragma once
// The --domain and --goal flags shared by every command that works on a domain.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "ggk/core/domain.h"

namespace ggk::cli {

struct DomainFlags {
  std::string spec;
  std::string goal = "absorbing";

  /// Adds --domain (required) and --goal to `command`.
  void Add(CLI::App* command);
  /// Loads the domain; throws ggk::Error subtypes with a one-line reason.
  std::unique_ptr<Domain> Load() const;
};

}  // namespace ggk::cli
