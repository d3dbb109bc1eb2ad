#include "recording/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace trike {

namespace fs = std::filesystem;

fs::path temporary_path(const fs::path& target) {
  fs::path temporary = target;
  temporary += kTemporaryInfix + std::to_string(static_cast<long long>(::getpid()));
  return temporary;
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)), temporary_(temporary_path(target_)) {}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::commit() {
  if (done_) throw std::logic_error("AtomicFile: " + target_.string() + " committed or discarded already");
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) {
    discard();
    throw std::runtime_error("cannot rename " + temporary_.string() + " to " + target_.string() + ": " + ec.message());
  }
  done_ = true;
}

void AtomicFile::discard() {
  if (done_) return;
  done_ = true;
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile file{fs::path(path)};
  {
    std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + file.temporary().string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + file.temporary().string());
  }
  file.commit();
}

void copy_file_atomically(const fs::path& from, const fs::path& to) {
  AtomicFile file{to};
  std::error_code ec;
  fs::copy_file(from, file.temporary(), fs::copy_options::overwrite_existing, ec);
  if (ec)
    throw std::runtime_error("cannot copy " + from.string() + " to " + file.temporary().string() + ": " + ec.message());
  file.commit();
}

}  // namespace trike
