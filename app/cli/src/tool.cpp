#include <cstdio>

#include "tool.hpp"

namespace fastnav::cli {

Tool::Tool(std::string name, std::string about, Platform platform)
    : impl_(std::make_unique<Impl>(std::move(name), std::move(about), std::move(platform))) {
  impl_->app.require_subcommand(1);
}

Tool::~Tool() = default;

int Tool::run(int argc, char** argv) {
  CLI::App& app = impl_->app;
  if (argc > 1 && argv[1][0] != '-' && app.get_subcommands([&](CLI::App* c) { return c->check_name(argv[1]); }).empty()) {
    std::string names;
    for (const CLI::App* c : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + c->get_name();
    std::fprintf(stderr, "%s: unknown command '%s' (commands: %s; see --help)\n", impl_->name.c_str(), argv[1],
                 names.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return impl_->rc;
}

}  // namespace fastnav::cli
