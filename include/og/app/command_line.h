// The og command line: list, render, frame, new, run, gallery (README, "The og command").
#pragma once
#include <string>
#include <vector>

namespace og {

// Runs the command; returns the exit status: 0 success, 1 an error while running, 2 a mistake in
// the arguments (unknown option, missing or malformed value, value out of range). Every error is
// one line "og: error: …" on stderr, in plain words ("--frame must be a whole number from 1 …").
int RunCommandLine(int argc, char** argv);

// Parses the arguments (after the program name) without running anything: "" when they are
// valid or ask for help, else the one-line message RunCommandLine would print.
std::string CheckCommandLine(const std::vector<std::string>& args);

}  // namespace og
