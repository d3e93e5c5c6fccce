#pragma once
// The subcommands of `spheremesh`; each takes the arguments after its name and returns the
// process exit code (0 success, 1 bad input, 2 bad usage).
int run_approximate(int argc, char** argv);
int run_evaluate(int argc, char** argv);
int run_qem(int argc, char** argv);
