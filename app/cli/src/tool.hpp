#pragma once
// cli::Tool inside: the CLI11 application the command registrations add to, and the
// arguments they fill, kept alive until the command has run.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "fastnav/cli/cli.hpp"

namespace fastnav::cli {

struct Tool::Impl {
  Impl(std::string program, std::string about, Platform p)
      : name(std::move(program)), platform(std::move(p)), app(std::move(about), name) {}

  /// A new T owned by the tool, for a command's arguments (its options write into it).
  template <class T>
  T& keep() {
    auto held = std::make_shared<T>();
    T& ref = *held;
    kept.push_back(std::move(held));
    return ref;
  }

  std::string name;
  Platform platform;
  CLI::App app;
  int rc = 0;  ///< the command's exit code, set by its callback
  std::vector<std::shared_ptr<void>> kept;
};

}  // namespace fastnav::cli
