#pragma once
// Every file trike writes reaches its name through here: it is written to a
// temporary in the same directory, NAME.tmp.PID, and renamed over NAME, so
// that no reader, and no process killed halfway, ever leaves a file cut
// short under its final name. The rename stays within one directory and so
// within one file system, where it replaces the name in one step.
// remove_stale_temporaries (recording/output_path.hpp) recognises the
// temporaries that a killed process leaves.

#include <filesystem>
#include <string>

namespace trike {

// What separates a temporary's target name from the writer's PID.
inline constexpr const char* kTemporaryInfix = ".tmp.";

// The temporary of `target` for this process: unique per process, so that
// concurrent writers of different runs in one directory do not collide.
std::filesystem::path temporary_path(const std::filesystem::path& target);

// A temporary beside `target` for writers that need a path of their own
// (libpng, ffmpeg): write temporary(), then commit(). Destroyed without
// commit() (an error on the way), it removes the temporary.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }
  // Renames the temporary over the target. Throws std::runtime_error naming
  // both (the temporary is removed).
  void commit();
  // Removes the temporary (nothing is written under the target).
  void discard();

 private:
  std::filesystem::path target_, temporary_;
  bool done_ = false;
};

// Writes `content` to `path` atomically. Throws std::runtime_error naming the
// path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

// Copies `from` to `to` atomically (a copy killed halfway leaves no file cut
// short under `to`). Throws std::runtime_error on failure.
void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace trike
