#pragma once
// Number and string formatting shared by the recorders: numbers in their
// shortest form that reads back to the same double, so a recorded run (and a
// command file made from it) loses nothing.

#include <string>

namespace trike {

// Shortest round-trip decimal form of a finite double ("0.01", "1e-09").
std::string format_double(double value);
// As format_double, but always a TOML float ("1.0" rather than "1").
std::string format_toml_float(double value);
// A TOML basic string literal with quotes and escapes.
std::string toml_quoted(const std::string& text);

}  // namespace trike
