#pragma once
// The exit status of `sinew`, the same for every subcommand (README.md, "Exit status").
namespace sinew::cli {

inline constexpr int kExitSuccess = 0;     // done; every result is a solution
inline constexpr int kExitInputError = 1;  // a file or a value given is wrong: nothing computed or written
inline constexpr int kExitUnsolved = 2;    // done and reported (written), but some request has no
                                           // solution: infeasible torques, a solver that did not
                                           // converge, a frame without scapulothoracic contact
inline constexpr int kExitUsageError = 64; // the command line itself: an unknown or missing option,
                                           // a missing value (EX_USAGE of BSD's sysexits.h)
inline constexpr int kExitSignalBase = 128;  // + the signal's number when interrupted (130: Ctrl-C)

}  // namespace sinew::cli
