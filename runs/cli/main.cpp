// vsgrasp: the command-line program (runs/cli/cli_main.h).
#include "runs/cli/cli_main.h"

int main(int argc, char** argv) { return vsgrasp::runs::run_cli(argc, argv); }
