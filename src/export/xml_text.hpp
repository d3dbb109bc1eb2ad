#pragma once
// Small helpers for writing XML by hand: escaped text and attributes, numbers
// in their shortest round-trip form (so an exported model holds the scene's
// values exactly), and vectors as space-separated numbers.

#include <Eigen/Core>
#include <string>

namespace trike::xml {

// Text escaped for an attribute value or element content (& < > " ').
std::string escaped(const std::string& text);
// Text safe inside <!-- -->: no "--", no trailing '-'.
std::string comment_safe(const std::string& text);
// Shortest round-trip form of a finite double ("0.3", "1e-09").
std::string num(double value);
// "x y z"
std::string vec(const Eigen::Vector3d& v);
// Attribute ` name="value"` (value escaped).
std::string attr(const std::string& name, const std::string& value);
std::string attr(const std::string& name, double value);
std::string attr(const std::string& name, const Eigen::Vector3d& value);

}  // namespace trike::xml
