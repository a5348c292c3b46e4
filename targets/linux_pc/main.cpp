#include "fastnav/cli/cli.hpp"

int main(int argc, char** argv) { return fastnav::cli::run(argc, argv); }
