#pragma once
// The `soilbin` command line: run, compare, render, montage, metrics, info. Exit codes: 0
// success, 1 a run that failed, 2 bad input (the scenario or the command line).
namespace soilbin {

int soilbin_main(int argc, char** argv);

}  // namespace soilbin
