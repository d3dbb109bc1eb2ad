#pragma once
// Reading untrusted text files with bounded memory and time: the file must be
// a regular file (a FIFO would block for ever, /dev/zero never ends) of at
// most a stated size, and a line is read up to a stated length, so that a
// sparse file of zeros without a newline is refused instead of filling memory.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>

#include "scene/input_error.hpp"

namespace trike {

// Throws InputError "PATH: ..." unless `path` names a regular file of at most
// `max_bytes` bytes. `what` names the file's role ("trajectory", "command file").
// A path that does not exist passes (the caller's open reports it).
inline void check_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_regular_file(status)) throw InputError(path.string() + ": not a regular file (expected a " + what + ")");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > max_bytes)
    throw InputError(path.string() + ": the " + what + " has " + std::to_string(bytes) +
                     " bytes; the limit is " + std::to_string(max_bytes) + " bytes");
}

// The whole text of an input file read at once (scene, sweep and bounds
// files, which the TOML parser takes whole): a regular file of at most
// `max_bytes` bytes. Throws InputError "PATH: not a regular file (expected a
// WHAT)", "PATH: the WHAT is larger than the limit of N bytes", "PATH: cannot
// open the WHAT" or "PATH: cannot read the WHAT", `what` naming the file's
// role ("scene file").
inline std::string read_bounded_text_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(path + ": not a regular file (expected a " + what + ")");
  if (const std::uintmax_t bytes = fs::file_size(path, ec); !ec && bytes > max_bytes)
    throw InputError(path + ": the " + what + " is larger than the limit of " + std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the " + what);
  return text.str();
}

// std::getline with a bound: reads up to '\n' (dropped) or the end of the
// stream into `line`. Returns false at the end of the stream with nothing
// read. Sets `too_long` (and stops reading) when the line passes `max_bytes`.
inline bool read_bounded_line(std::istream& in, std::string& line, std::size_t max_bytes, bool& too_long) {
  line.clear();
  too_long = false;
  std::streambuf* buffer = in.rdbuf();
  if (!buffer || !in.good()) return false;
  for (;;) {
    const int c = buffer->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return !line.empty();
    }
    if (c == '\n') return true;
    if (line.size() >= max_bytes) {
      too_long = true;
      return true;
    }
    line.push_back(static_cast<char>(c));
  }
}

// Drops a UTF-8 byte order mark at the start of `line` (spreadsheets write one).
inline void drop_utf8_bom(std::string& line) {
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
}

}  // namespace trike
