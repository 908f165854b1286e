#include "cli/commands.hpp"

int main(int argc, char** argv) { return soilbin::soilbin_main(argc, argv); }
