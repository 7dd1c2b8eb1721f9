// partsynth command-line entry point: dispatches to the subcommands in partsynth/cli.
#include "partsynth/cli.h"

int main(int argc, char** argv) { return partsynth::cli::run(argc, argv); }
