// placeholder, replaced below
#include "partsynth/commands.h"
namespace partsynth::cli {
void add_synth_command(CLI::App&, const GlobalOptions&, Action&) {}
}
