#include "export/xml_text.hpp"

#include "recording/text_format.hpp"

namespace trike::xml {

namespace {
// XML 1.0 allows no control characters but tab, newline and carriage return,
// not even as references; a scene name may hold any.
char printable(char ch) {
  const auto u = static_cast<unsigned char>(ch);
  return (u < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || u == 0x7f ? ' ' : ch;
}
}  // namespace

std::string escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char raw : text) {
    const char ch = printable(raw);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string comment_safe(const std::string& text) {
  std::string out;
  for (char raw : text) {
    const char ch = printable(raw);
    if (ch == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += ch;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

std::string num(double value) { return format_double(value); }

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string attr(const std::string& name, const std::string& value) { return " " + name + "=\"" + escaped(value) + "\""; }
std::string attr(const std::string& name, double value) { return attr(name, num(value)); }
std::string attr(const std::string& name, const Eigen::Vector3d& value) { return attr(name, vec(value)); }

}  // namespace trike::xml
