#pragma once
// Each subcommand of the `fe2dem` program is one function with main()'s signature; the
// arguments start at the subcommand's own name (argv[0] == "rve", ...).

namespace fe2dem::apps
{
  int rve_main(int argc, char **argv);
  int macro_main(int argc, char **argv);
  int curves_main(int argc, char **argv);
} // namespace fe2dem::apps
