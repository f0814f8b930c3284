// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_ATOMIC_FILE_H
#define ISI_SUPPORT_ATOMIC_FILE_H

// Output files of the programs: checked for writability before any computation, written under a
// temporary name in the same directory and renamed into place, so that a failed or
// interrupted run never leaves a partial file under the final name. The directory of a
// sequence is made when it is first needed, and removed again if the run fails before
// anything is written into it.

#include <isi_support/errors.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

// The signal handler may only make async-signal-safe calls: the system's own ones.
#if defined(_WIN32)
#include <direct.h> // _rmdir
#else
#include <unistd.h> // unlink, rmdir
#endif

namespace isi_support {

/// The lower-case extension of the file name of `path` without the dot ("" if none).
inline std::string extension_of(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  if(ext.size() <= 1) return ""; // none, or a name ending with a dot
  ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// The directory part of `path` ("." if none).
inline std::string directory_of(const std::string& path)
{
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

inline std::string join_path(const std::string& directory, const std::string& name)
{
  return (std::filesystem::path(directory) / name).string();
}

namespace atomic_file_internal {

namespace fs = std::filesystem;

inline bool is_directory(const std::string& path)
{
  std::error_code ec;
  return fs::is_directory(path, ec);
}

inline bool exists(const std::string& path)
{
  std::error_code ec;
  return fs::exists(path, ec);
}

/// A suffix that makes the names of this process's temporaries and probes unique among
/// concurrent runs: 64 random bits, drawn once.
inline const std::string& unique_suffix()
{
  static const std::string suffix = [] {
    std::random_device device;
    std::seed_seq seed{device(), device(), unsigned(std::chrono::steady_clock::now().time_since_epoch().count())};
    std::mt19937_64 generator(seed);
    char text[17];
    std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(generator()));
    return std::string(text);
  }();
  return suffix;
}

/// The directory `directory`, absolute and normalised, without a trailing separator.
inline fs::path normalised_directory(const std::string& directory)
{
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(directory, ec), ec);
  if(ec) p = fs::absolute(directory, ec).lexically_normal();
  if(!p.has_filename() && p != p.root_path()) p = p.parent_path();
  return p;
}

inline void check_writable_directory(const std::string& directory, const std::string& what)
{
  if(!exists(directory)) throw Usage_error(what + ": the directory " + directory + " does not exist");
  if(!is_directory(directory)) throw Usage_error(what + ": " + directory + " is not a directory");
  // Only creating a file tells whether one can be made: permission bits do not say it for root,
  // nor for read-only mounts, nor for /proc and /sys, where nobody can. The probe is removed at once.
  const std::string probe = join_path(directory, ".isometric_interpolation-probe-" + unique_suffix());
  std::FILE* file = std::fopen(probe.c_str(), "wx");
  if(file == nullptr)
    throw Usage_error(what + ": cannot create files in the directory " + directory + " (" + std::strerror(errno) + ")");
  std::fclose(file);
  std::remove(probe.c_str());
}

/// The temporary being written and the directory made, for the signal handler (fixed buffers:
/// async-signal-safe). Empty strings when there is none.
inline char* current_temporary()
{
  static char name[4096] = "";
  return name;
}

inline char* current_directory()
{
  static char name[4096] = "";
  return name;
}

inline void set_name(char* buffer, const std::string& name)
{
  std::strncpy(buffer, name.c_str(), 4095);
  buffer[4095] = '\0';
}

extern "C" inline void remove_temporary_and_exit(int signal_number)
{
#if defined(_WIN32)
  if(current_temporary()[0] != '\0') std::remove(current_temporary());
  if(current_directory()[0] != '\0') _rmdir(current_directory()); // only if empty
#else
  if(current_temporary()[0] != '\0') ::unlink(current_temporary());
  if(current_directory()[0] != '\0') ::rmdir(current_directory()); // only if empty
#endif
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

} // namespace atomic_file_internal

/// Checks before any computation that `path` can be written as a file: its directory exists
/// and is writable, and it is not itself a directory. A file of `directory_to_make`, the
/// directory of a sequence that `check_output_directory()` found can be made, only needs a
/// name. `what` names the option in messages.
/// \throws Usage_error naming the path and the problem
inline void check_output_file(const std::string& path, const std::string& what, const std::string& directory_to_make = "")
{
  namespace in = atomic_file_internal;
  if(path.empty() || !std::filesystem::path(path).has_filename()) throw Usage_error(what + ": '" + path + "' is not a file name");
  if(!directory_to_make.empty() &&
     in::normalised_directory(directory_of(path)) == in::normalised_directory(directory_to_make))
    return;
  if(in::is_directory(path)) throw Usage_error(what + ": " + path + " is a directory, not a file");
  in::check_writable_directory(directory_of(path), what + ": " + path);
  if(in::exists(path)) {
    // Opened for appending, which changes nothing, to know that it could be written.
    std::FILE* file = std::fopen(path.c_str(), "ab");
    if(file == nullptr) throw Usage_error(what + ": " + path + " is not writable");
    std::fclose(file);
  }
}

/// Checks that `directory` exists and is writable, or can be created (its parent does and is).
/// Nothing is created: `Output_directory::make()` does it when the first file is written.
inline void check_output_directory(const std::string& directory, const std::string& what)
{
  namespace in = atomic_file_internal;
  if(directory.empty()) throw Usage_error(what + ": the directory name is empty");
  if(in::exists(directory)) { in::check_writable_directory(directory, what); return; }
  std::string trimmed = directory;
  while(trimmed.size() > 1 && (trimmed.back() == '/' || trimmed.back() == char(std::filesystem::path::preferred_separator)))
    trimmed.pop_back();
  in::check_writable_directory(directory_of(trimmed), what + ": cannot create " + directory);
}

/// The output directory of a sequence: `make()` creates it if it does not exist. A directory
/// this run made is removed again, if nothing was written into it, when the object goes out of
/// scope before `keep()` (a failed run) and on SIGINT, SIGTERM or SIGHUP.
class Output_directory
{
public:
  /// `path` may be empty: then there is no directory and `make()` does nothing.
  explicit Output_directory(std::string path) : m_path(std::move(path)) {}
  Output_directory(const Output_directory&) = delete;
  Output_directory& operator=(const Output_directory&) = delete;

  ~Output_directory()
  {
    if(!m_is_made) return;
    atomic_file_internal::current_directory()[0] = '\0';
    std::error_code ec;
    if(!m_is_kept) std::filesystem::remove(m_path, ec); // fails, leaving it, if it is not empty
  }

  /// \throws Write_error if it cannot be created
  void make()
  {
    if(m_path.empty() || atomic_file_internal::is_directory(m_path)) return;
    std::error_code ec;
    if(!std::filesystem::create_directory(m_path, ec)) {
      if(atomic_file_internal::is_directory(m_path)) return; // made by someone else meanwhile
      throw Write_error(m_path + ": cannot create the directory (" + ec.message() + ")");
    }
    m_is_made = true;
    atomic_file_internal::set_name(atomic_file_internal::current_directory(), m_path);
  }

  /// The run succeeded: the directory stays.
  void keep() { m_is_kept = true; }

private:
  std::string m_path;
  bool m_is_made = false, m_is_kept = false;
};

/// Installs handlers so that SIGINT, SIGTERM and SIGHUP remove the temporary being written
/// (and the output directory made, while it is empty).
inline void remove_temporaries_on_signals()
{
  for(int s : {SIGINT, SIGTERM}) std::signal(s, atomic_file_internal::remove_temporary_and_exit);
#ifdef SIGHUP
  std::signal(SIGHUP, atomic_file_internal::remove_temporary_and_exit);
#endif
}

/// Writes `path` by calling `write(temporary_name)`, which returns false on failure, then
/// renames the temporary to `path`. The temporary lives in the same directory (rename is atomic
/// there) and keeps the extension, since CGAL's writers choose the format from it.
/// \throws Write_error naming `path`; the temporary is removed
template <typename Writer>
void write_atomically(const std::string& path, Writer write)
{
  namespace in = atomic_file_internal;
  const std::filesystem::path target(path);
  const std::string temporary =
    (target.parent_path() / (target.stem().string() + ".partial-" + in::unique_suffix() + target.extension().string()))
      .string(); // the extension as given
  char* pending = in::current_temporary();
  in::set_name(pending, temporary);
  bool is_written = false;
  try {
    is_written = write(temporary);
  } catch(...) {
    std::remove(temporary.c_str());
    pending[0] = '\0';
    throw;
  }
  std::string reason;
  if(!is_written) {
    reason = "the writer failed";
  } else {
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec); // replaces an existing file, also on Windows
    if(ec) reason = ec.message();
  }
  if(!reason.empty()) {
    std::remove(temporary.c_str());
    pending[0] = '\0';
    throw Write_error(path + ": cannot write the file (" + reason + ")");
  }
  pending[0] = '\0';
}

/// Writes the text `content` to `path` atomically, or to standard output if `path` is "-".
inline void write_text_atomically(const std::string& path, const std::string& content, std::ostream& standard_output)
{
  if(path == "-") { standard_output << content << std::flush; return; }
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << content;
    out.close();
    return bool(out);
  });
}

} // namespace isi_support

#endif // ISI_SUPPORT_ATOMIC_FILE_H
