// The `fe2dem` command: dispatches to one subcommand per use of the framework.
#include "subcommands.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
  struct Subcommand
  {
    const char *name;
    int (*run)(int, char **);
    const char *summary;
  };

  const Subcommand subcommands[] = {
      {"rve", fe2dem::apps::rve_main, "run a DEM scene (standalone RVE) from a .prm file"},
      {"macro", fe2dem::apps::macro_main, "run a deal.II macro-scale solid mechanics job"},
      {"curves", fe2dem::apps::curves_main,
       "homogenised stress-strain curves of periodic samples along strain paths"},
  };

  void print_usage(std::ostream &out)
  {
    out << "usage: fe2dem <subcommand> [arguments]\n\nsubcommands:\n";
    for (const auto &s : subcommands)
      out << "  " << s.name << std::string(8 - std::strlen(s.name), ' ') << s.summary << '\n';
    out << "\n`fe2dem <subcommand> --help` and `fe2dem <subcommand> --print-parameters` "
           "describe each one.\n";
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)
  {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  for (const auto &s : subcommands)
    if (std::strcmp(argv[1], s.name) == 0)
    {
      try
      {
        return s.run(argc - 1, argv + 1);
      }
      catch (const dealii::ExceptionBase &e)
      {
        // deal.II's what() adds the source line and a stack trace: the user needs the cause
        std::ostringstream info;
        e.print_info(info);
        std::string message = info.str();
        message.erase(0, message.find_first_not_of(" \n"));
        message.erase(message.find_last_not_of(" \n") + 1);
        std::cerr << "fe2dem " << s.name << ": error: " << message << '\n';
        return 1;
      }
      catch (const std::exception &e)
      {
        std::cerr << "fe2dem " << s.name << ": error: " << e.what() << '\n';
        return 1;
      }
    }
  std::cerr << "fe2dem: unknown subcommand '" << argv[1] << "'\n\n";
  print_usage(std::cerr);
  return 2;
}
