// rmpd: the command-line client of rmpd servers (see CliArguments.h for its forms).
#include <iostream>

#include "client/cli/CliCommands.h"

int main(int argc, char** argv) {
  return rmpd::runCli(argc, argv, std::cout, std::cerr);
}
