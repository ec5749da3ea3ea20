#pragma once
// The one way servodem replaces a file (restart files, data files, per-snapshot dumps, time
// series indexes): the bytes go to a new temporary file beside the target, created with a
// unique name (O_CREAT|O_EXCL|O_NOFOLLOW, mode 0600, so a planted link is never followed and
// two runs never share it), are flushed to disk, and the file is renamed over the target. The
// target is therefore always the old or the new complete file. Temporaries of this naming
// pattern that a killed run left behind are removed after the next successful write.
//
// Restart and data files are also synced to disk (file and folder) before and after the
// rename, so they survive a crash of the machine. Snapshot outputs (dumps, mesh exports, time
// series indexes) skip the two fsyncs (Sync::rename_only): the rename alone keeps the target
// whole or old, write and close errors (a full disk) are still checked, and a visualisation
// snapshot need not outlive a power cut. The fsyncs were most of the cost of a dump every few
// hundred steps (the packing tutorial: 1200 of them, ~2/3 of its loop time in output).
// Their folder is also searched for stale temporaries only once per run (see atomic_file.cpp).
//
// A target that exists and is a device (/dev/null, /dev/full) is written in place: renaming
// over it would replace the device node. A FIFO is written only if a program reads it (an open
// that waits for a reader would block the run forever); a socket is refused.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace servodem {

/// Whether commit() syncs the file and its folder to disk before and after the rename.
enum class Sync { disk, rename_only };

class AtomicFile {
 public:
  /// Creates the temporary file for `path`. `what` names the target in messages ("restart
  /// file"). Throws Error(io) "cannot write WHAT 'PATH': reason".
  AtomicFile(std::string path, std::string what, Sync sync = Sync::disk);
  /// Without commit(): the temporary file is removed and the target left as it was.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t n);
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// Bytes written so far.
  std::size_t written() const { return written_ + buffer_.size(); }
  /// Flushes, syncs (Sync::disk), renames over the target and removes stale temporaries.
  /// Throws Error(io).
  void commit();

  const std::string& path() const { return path_; }
  /// The temporary file's path (the target itself when written in place).
  const std::string& temporary_path() const { return tmp_; }

 private:
  void flush_buffer();
  void abandon();
  [[noreturn]] void fail(const std::string& why);

  std::string path_, what_, tmp_;
  int fd_ = -1;
  bool in_place_ = false;
  Sync sync_ = Sync::disk;
  std::size_t written_ = 0;
  std::vector<unsigned char> buffer_;
};

/// Writes `text` to `path` through an AtomicFile.
void write_file_atomically(const std::string& path, std::string_view text, const std::string& what,
                           Sync sync = Sync::disk);

/// Whether `name` (a file name without folder) is one of AtomicFile's temporaries for
/// `target_name`, and the process that made it is gone.
bool is_stale_temporary(const std::string& name, const std::string& target_name);

}  // namespace servodem
